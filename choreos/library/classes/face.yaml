# An articulated head, 15 bone roles. The skull is the patriarch, pointing up
# from the top of the neck; the face looks toward +z. Eyes, lids, jaw and
# nose point forward (+z); the lids pivot at the eyes' centres and close with
# a positive tilt; the jaw opens with a positive tilt; the pupils ride on the
# eyes, so turning an eye (roll: left and right, tilt: up and down) moves its
# pupil.
class: face
bones:
  skull:
    hair:
    jaw:
    mouth:
    nose:
    l_eye: {l_pupil}
    r_eye: {r_pupil}
    l_lid:
    r_lid:
    l_brow:
    r_brow:
    l_ear:
    r_ear:
