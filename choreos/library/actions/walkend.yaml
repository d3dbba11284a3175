# From the walk's frame 0 (left heel down, right leg behind) back to standing
# (12 frames): the left foot stays planted while the body rocks over it,
# slowing down; the right foot pushes off, swings forward and lands beside
# the left one. The body travels 0.334 m at the reference size (pelvis
# 0.15 m, legs 0.86 m; times pelvis / 0.15 for other figures): 0.198 by
# frame 4, 0.303 by frame 8; a path keyed so keeps the left foot from
# sliding.
action: walkend
class: biped
reference: 0.15
advance: [0, 0, 0.334]
bones:
  pelvis:   # rises out of the bob, stops rolling
    - {roll: 4, translate: [0, -0.059, 0]}
    - {roll: 1.5, translate: [0, -0.011, 0], frames: 4}
    - {roll: 0.5, translate: [0, -0.0005, 0], frames: 4}
    - {roll: 0, translate: [0, 0, 0], frames: 4}
  spine:   # from the walk's lean back to upright
    - {roll: -7, tilt: 4}
    - {roll: 0, tilt: 0, frames: 12, ease: 1}
  neck:
    - {roll: 3, tilt: -4}
    - {roll: 0, tilt: 0, frames: 12, ease: 1}
  l_upperarm:   # arms from the walk's frame 0 to hanging
    - {tilt: 30}
    - {tilt: 0, frames: 12, ease: 1}
  r_upperarm:
    - {tilt: -20}
    - {tilt: 0, frames: 12, ease: 1}
  r_forearm:
    - {tilt: -35}
    - {tilt: 0, frames: 10, ease: 1}
    - {hold: 2}
  l_thigh:   # the left leg, just landed, stands and comes upright
    - {tilt: -22}
    - {tilt: -9, frames: 4}
    - {tilt: -2, frames: 4}
    - {tilt: 0, frames: 4}
  l_foot:
    - {tilt: 16}
    - {tilt: 12.25, frames: 3}
    - {tilt: 9, frames: 1}
    - {tilt: 2, frames: 4}
    - {tilt: 0, frames: 4}
  r_thigh:   # the right leg pushes off and swings forward beside it
    - {tilt: 22}
    - {tilt: 21, frames: 2}
    - {tilt: 6, frames: 3}
    - {tilt: -4, frames: 3}
    - {tilt: 0, frames: 4}
  r_calf:
    - {tilt: 0}
    - {tilt: 30, frames: 2}
    - {tilt: 52, frames: 3}
    - {tilt: 20, frames: 3}
    - {tilt: 0, frames: 4}
  r_foot:
    - {tilt: -22}
    - {tilt: -11, frames: 2}
    - {tilt: -48, frames: 3}
    - {tilt: -18, frames: 3}
    - {tilt: 0, frames: 4}
