# Saying "bye" (class face, 30 frames): the head turns 25 degrees to its
# right and cocks to one side (a swivel of the skull), the eyes glance with
# it, and the jaw opens wide once, "bye-e", the brows lift; the lids half
# close for a friendly squint; then all comes back to rest.
action: bye
class: face
bones:
  skull:
    - {roll: 25, swivel: -7, frames: 7, ease: 1}
    - {hold: 15}
    - {roll: 0, swivel: 0, frames: 8, ease: 1}
  jaw:
    - {hold: 6}
    - {tilt: 8, frames: 3}
    - {tilt: 24, frames: 5, ease: 1}      # "bye"
    - {hold: 4}
    - {tilt: 6, frames: 4}
    - {tilt: 0, frames: 4, ease: 1}
    - {hold: 4}
  l_eye:
    - {roll: 15, tilt: -5, frames: 4, ease: 1}
    - {hold: 18}
    - {roll: 0, tilt: 0, frames: 6, ease: 1}
    - {hold: 2}
  r_eye:
    - {roll: 15, tilt: -5, frames: 4, ease: 1}
    - {hold: 18}
    - {roll: 0, tilt: 0, frames: 6, ease: 1}
    - {hold: 2}
  l_lid:
    - {hold: 12}
    - {tilt: 45, frames: 4, ease: 1}
    - {hold: 6}
    - {tilt: 0, frames: 6, ease: 1}
    - {hold: 2}
  r_lid:
    - {hold: 12}
    - {tilt: 45, frames: 4, ease: 1}
    - {hold: 6}
    - {tilt: 0, frames: 6, ease: 1}
    - {hold: 2}
  l_brow:
    - {translate: [0, 0.01, 0], frames: 6, ease: 1}
    - {hold: 14}
    - {translate: [0, 0, 0], frames: 8, ease: 1}
    - {hold: 2}
  r_brow:
    - {translate: [0, 0.01, 0], frames: 6, ease: 1}
    - {hold: 14}
    - {translate: [0, 0, 0], frames: 8, ease: 1}
    - {hold: 2}
