# A blink (class face, 8 frames): the upper lids swing down over the eyes in
# 2 frames (a tilt of 120 degrees from their open rest of -30: closed), stay
# shut for one, and open again in 4, eased; the brows dip a little with them.
action: blink
class: face
bones:
  l_lid:
    - {tilt: 120, frames: 2}
    - {hold: 1}
    - {tilt: 0, frames: 4, ease: 1}
    - {hold: 1}
  r_lid:
    - {tilt: 120, frames: 2}
    - {hold: 1}
    - {tilt: 0, frames: 4, ease: 1}
    - {hold: 1}
  l_brow:
    - {translate: [0, -0.003, 0], frames: 2}
    - {hold: 1}
    - {translate: [0, 0, 0], frames: 4, ease: 1}
    - {hold: 1}
  r_brow:
    - {translate: [0, -0.003, 0], frames: 2}
    - {hold: 1}
    - {translate: [0, 0, 0], frames: 4, ease: 1}
    - {hold: 1}
