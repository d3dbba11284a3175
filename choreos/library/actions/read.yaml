# Reading, seated (12 frames, then held): the right arm comes up in front of
# the chest, the upper arm forward and in, the forearm raised toward the
# face, the hand turned so that what it holds faces the reader; the head
# bows a little. Played as a layer over the right arm (and the neck) of a
# figure seated by sit, so the legs keep the seat; a pin puts the hand where
# the thing read must be, and the hand keeps this turn (`keep`).
action: read
class: biped
bones:
  r_upperarm:
    - {tilt: -35, swivel: -12, frames: 12, ease: 1}
  r_forearm:
    - {tilt: -85, frames: 12, ease: 1}
  r_hand:
    - {roll: -60, tilt: 20, frames: 12, ease: 1}
  neck:
    - {tilt: 10, frames: 12, ease: 1}
