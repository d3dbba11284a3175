# One cycle of walking: two steps, 24 frames at natural timing (one second
# at 24 fps). Frame 0 (and 24, the pose repeats) is the left heel striking
# the floor: left leg forward, right leg behind, right arm forward, left arm
# back. Legs: the stance leg stays straight and sweeps from -22 to +22
# degrees at a steady rate while its foot stays flat (foot = -(thigh + calf));
# the trailing foot rolls onto its toe and the knee bends 58 degrees to carry
# it forward. The pelvis bobs down at double support (translate, at the
# reference size: 0.15 m of pelvis, legs 0.86 m long), rolls 4 degrees with
# the legs; the chest leans 4 degrees forward and counter-rolls. The arms
# follow the thesis (section 4.1): the upper arm starts 30 degrees back,
# swings forward for 12 frames and back for 12; the forearm holds 6 frames,
# swings 35 degrees forward in 6, returns in 6 and holds 6.
# Positive tilt swings a hanging limb backward; negative swings it forward.
# advance: the stance foot travels 4 L sin(22) + 4 (0.085) sin(4) per cycle.
action: walk
class: biped
reference: 0.15
cyclic: true
advance: [0, 0, 1.3124]
bones:
  pelvis:   # bob (translate, at reference size) and roll with the legs
    - {roll: 4, translate: [0, -0.059, 0]}
    - {roll: 2.83, translate: [0, -0.014, 0], frames: 3}
    - {roll: 0, translate: [0, 0, 0], frames: 3}
    - {roll: -2.83, translate: [0, -0.014, 0], frames: 3}
    - {roll: -4, translate: [0, -0.059, 0], frames: 3}
    - {roll: -2.83, translate: [0, -0.014, 0], frames: 3}
    - {roll: 0, translate: [0, 0, 0], frames: 3}
    - {roll: 2.83, translate: [0, -0.014, 0], frames: 3}
    - {roll: 4, translate: [0, -0.059, 0], frames: 3}
  spine:   # leans forward, shoulders counter-roll
    - {roll: -7, tilt: 4}
    - {roll: 7, frames: 12, ease: 1}
    - {roll: -7, frames: 12, ease: 1}
  neck:   # keeps the head level and looking ahead
    - {roll: 3, tilt: -4}
    - {roll: -3, frames: 12, ease: 1}
    - {roll: 3, frames: 12, ease: 1}
  l_upperarm:   # back 30, forward to -20, back
    - {tilt: 30}
    - {tilt: -20, frames: 12, ease: 1}
    - {tilt: 30, frames: 12, ease: 1}
  l_forearm:   # the thesis: hold 6, swing 35 forward in 6, return in 6, hold 6
    - {hold: 6}
    - {tilt: -35, frames: 6}
    - {tilt: 0, frames: 6}
    - {hold: 6}
  r_upperarm:   # half a cycle later
    - {tilt: -20}
    - {tilt: 30, frames: 12, ease: 1}
    - {tilt: -20, frames: 12, ease: 1}
  r_forearm:
    - {tilt: -35}
    - {tilt: 0, frames: 6}
    - {hold: 12}
    - {tilt: -35, frames: 6}
  l_thigh:   # stance 0-12 (straight, steady), push-off 12-14, swing 14-24
    - {tilt: -22}
    - {tilt: 22, frames: 12}
    - {tilt: 21, frames: 2}
    - {tilt: -6, frames: 3}
    - {tilt: -23, frames: 3}
    - {tilt: -22, frames: 4}
  l_calf:
    - {tilt: 0, hold: 12}
    - {tilt: 30, frames: 2}
    - {tilt: 58, frames: 3}
    - {tilt: 22, frames: 3}
    - {tilt: 3, frames: 2}
    - {tilt: 0, frames: 2}
  l_foot:   # flat on the floor 3-12, on its toe at 14
    - {tilt: 16}
    - {tilt: 11, frames: 3}
    - {tilt: -22, frames: 9}
    - {tilt: -11, frames: 2}
    - {tilt: -42, frames: 3}
    - {tilt: -3, frames: 3}
    - {tilt: 13.5, frames: 2}
    - {tilt: 16, frames: 2}
  r_thigh:   # the left leg half a cycle (12 frames) later
    - {tilt: 22}
    - {tilt: 21, frames: 2}
    - {tilt: -6, frames: 3}
    - {tilt: -23, frames: 3}
    - {tilt: -22, frames: 4}
    - {tilt: 22, frames: 12}
  r_calf:
    - {tilt: 0}
    - {tilt: 30, frames: 2}
    - {tilt: 58, frames: 3}
    - {tilt: 22, frames: 3}
    - {tilt: 3, frames: 2}
    - {tilt: 0, frames: 2, hold: 12}
  r_foot:
    - {tilt: -22}
    - {tilt: -11, frames: 2}
    - {tilt: -42, frames: 3}
    - {tilt: -3, frames: 3}
    - {tilt: 13.5, frames: 2}
    - {tilt: 16, frames: 2}
    - {tilt: 11, frames: 3}
    - {tilt: -22, frames: 9}
