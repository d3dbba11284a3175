# Looking up and to the left (24 frames): the chest (a little) and the neck turn toward
# the figure's left (negative roll) and the neck lifts the head a little over
# 6 frames, hold 12, and come back in 6. Mirrored, it looks to the right.
# An aim pin on the head makes the gaze exact; this turns the body with it.
action: look
class: biped
bones:
  spine:
    - {roll: -5, frames: 6, ease: 1}
    - {hold: 12}
    - {roll: 0, frames: 6, ease: 1}
  neck:
    - {roll: -20, tilt: -8, frames: 6, ease: 1}
    - {hold: 12}
    - {roll: 0, tilt: 0, frames: 6, ease: 1}
