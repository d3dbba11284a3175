# From standing (the rest pose) to the start of a step: the walk's frame 0
# (12 frames). The right foot stays planted while the body rocks forward
# over it, slowly at first, so that the hips reach the walk's speed at the
# end; the left foot peels off heel first and swings forward to land on its
# heel. Translations are at the reference size (pelvis 0.15 m, legs 0.86 m).
# The body travels 0.327 m at the reference size (times pelvis / 0.15 for
# other figures): 0.031 by frame 4, 0.137 by frame 8; a path keyed so keeps
# the right foot from sliding.
action: walkstart
class: biped
reference: 0.15
advance: [0, 0, 0.327]
bones:
  pelvis:   # settles into the walk's bob and roll
    - {roll: 0.5, translate: [0, -0.0005, 0], frames: 4}
    - {roll: 1.5, translate: [0, -0.011, 0], frames: 4}
    - {roll: 4, translate: [0, -0.059, 0], frames: 4}
  spine:   # to the walk's lean and counter-roll
    - {roll: -7, tilt: 4, frames: 12, ease: 1}
  neck:
    - {roll: 3, tilt: -4, frames: 12, ease: 1}
  l_upperarm:   # to the walk's frame 0: left arm back, right arm forward
    - {tilt: 30, frames: 12, ease: 1}
  r_upperarm:
    - {tilt: -20, frames: 12, ease: 1}
  r_forearm:
    - {hold: 4}
    - {tilt: -35, frames: 8, ease: 1}
  l_thigh:   # the left leg swings forward to strike with its heel
    - {tilt: 0}
    - {tilt: 0.5, frames: 2}
    - {tilt: -4, frames: 1}
    - {tilt: -9, frames: 1}
    - {tilt: -16, frames: 2}
    - {tilt: -24, frames: 3}
    - {tilt: -22.5, frames: 2}
    - {tilt: -22, frames: 1}
  l_calf:
    - {tilt: 0}
    - {tilt: 1, frames: 2}
    - {tilt: 11, frames: 1}
    - {tilt: 23, frames: 1}
    - {tilt: 45, frames: 2}
    - {tilt: 14, frames: 3}
    - {tilt: 2, frames: 2}
    - {tilt: 0, frames: 1}
  l_foot:
    - {tilt: 0}
    - {tilt: -1.5, frames: 2}
    - {tilt: -6, frames: 1}
    - {tilt: -8, frames: 1}
    - {tilt: -25, frames: 2}
    - {tilt: 6, frames: 3}
    - {tilt: 14.5, frames: 2}
    - {tilt: 16, frames: 1}
  r_thigh:   # the right leg stands, sweeping back, its foot flat
    - {tilt: 0}
    - {tilt: 2, frames: 4}
    - {tilt: 9, frames: 4}
    - {tilt: 22, frames: 4}
  r_foot:
    - {tilt: 0}
    - {tilt: -2, frames: 4}
    - {tilt: -9, frames: 4}
    - {tilt: -22, frames: 4}
