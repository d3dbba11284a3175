# Saying "hello" (class face, 30 frames): the head turns 25 degrees to its
# right (a roll of the skull) and nods, the eyes glance the same way, the
# brows go up, and the jaw says two syllables, "hel-lo"; then all comes back
# to rest, so that any action can follow.
action: hello
class: face
bones:
  skull:
    - {roll: 25, tilt: 5, frames: 6, ease: 1}
    - {tilt: -3, frames: 10, ease: 1}
    - {tilt: 0, frames: 6, ease: 1}
    - {roll: 0, frames: 8, ease: 1}
  jaw:                               # positive tilt opens
    - {hold: 4}
    - {tilt: 14, frames: 3, ease: 0.5}    # "hel-"
    - {tilt: 3, frames: 3, ease: 0.5}
    - {tilt: 20, frames: 4, ease: 0.5}    # "-lo"
    - {hold: 3}
    - {tilt: 8, frames: 3}
    - {tilt: 0, frames: 5, ease: 1}
    - {hold: 5}
  l_eye:                             # roll: a glance to the right
    - {roll: 18, frames: 3, ease: 1}
    - {hold: 20}
    - {roll: 0, frames: 5, ease: 1}
    - {hold: 2}
  r_eye:
    - {roll: 18, frames: 3, ease: 1}
    - {hold: 20}
    - {roll: 0, frames: 5, ease: 1}
    - {hold: 2}
  l_brow:
    - {translate: [0, 0.008, 0], swivel: 6, frames: 5, ease: 1}
    - {hold: 14}
    - {translate: [0, 0, 0], swivel: 0, frames: 6, ease: 1}
    - {hold: 5}
  r_brow:
    - {translate: [0, 0.008, 0], swivel: -6, frames: 5, ease: 1}
    - {hold: 14}
    - {translate: [0, 0, 0], swivel: 0, frames: 6, ease: 1}
    - {hold: 5}
