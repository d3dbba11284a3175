# One cycle of walking: two steps, 24 frames at natural timing (one second
# at 24 fps). Frame 0 (and 24, the pose repeats) is the left heel striking
# the floor, the right foot behind rolling on its toe: both feet are on the
# floor for two frames of each step (double support), and one foot is on the
# floor at every frame, so a path that follows the heels and toes carries
# the figure smoothly. The legs are solved by inverse kinematics for bobby's
# legs (tools/walk-legs.py writes them, a pose a frame): the stance foot
# rolls over its heel (frames 0-2), stands flat (2-8) and rolls onto its toe
# (8-14), its point on the floor fixed while the body goes 0.62 m a step at
# the reference size, at a steady speed; the swing foot clears the floor.
# The pelvis bobs down at heel strike (translate, at the reference size:
# 0.15 m of pelvis, legs 0.86 m long); the chest leans 4 degrees forward and
# counter-rolls. The arms follow the thesis (section 4.1): the upper arm
# starts 30 degrees back, swings forward for 12 frames and back for 12; the
# forearm holds 6 frames, swings 35 degrees forward in 6, returns in 6 and
# holds 6. Positive tilt swings a hanging limb backward, and tips a foot's
# toe down.
action: walk
class: biped
reference: 0.15
cyclic: true
advance: [0, 0, 1.24]
bones:
  pelvis:   # the bob, at the reference size
    - {translate: [0, -0.04800, 0]}
    - {translate: [0, -0.04519, 0], frames: 1}
    - {translate: [0, -0.03750, 0], frames: 1}
    - {translate: [0, -0.02700, 0], frames: 1}
    - {translate: [0, -0.01650, 0], frames: 1}
    - {translate: [0, -0.00881, 0], frames: 1}
    - {translate: [0, -0.00600, 0], frames: 1}
    - {translate: [0, -0.00881, 0], frames: 1}
    - {translate: [0, -0.01650, 0], frames: 1}
    - {translate: [0, -0.02700, 0], frames: 1}
    - {translate: [0, -0.03750, 0], frames: 1}
    - {translate: [0, -0.04519, 0], frames: 1}
    - {translate: [0, -0.04800, 0], frames: 1}
    - {translate: [0, -0.04519, 0], frames: 1}
    - {translate: [0, -0.03750, 0], frames: 1}
    - {translate: [0, -0.02700, 0], frames: 1}
    - {translate: [0, -0.01650, 0], frames: 1}
    - {translate: [0, -0.00881, 0], frames: 1}
    - {translate: [0, -0.00600, 0], frames: 1}
    - {translate: [0, -0.00881, 0], frames: 1}
    - {translate: [0, -0.01650, 0], frames: 1}
    - {translate: [0, -0.02700, 0], frames: 1}
    - {translate: [0, -0.03750, 0], frames: 1}
    - {translate: [0, -0.04519, 0], frames: 1}
    - {translate: [0, -0.04800, 0], frames: 1}
  l_thigh:
    - {tilt: -23.810689}
    - {tilt: -25.996417, frames: 1}
    - {tilt: -23.438610, frames: 1}
    - {tilt: -20.171380, frames: 1}
    - {tilt: -15.610252, frames: 1}
    - {tilt: -10.744808, frames: 1}
    - {tilt: -6.615570, frames: 1}
    - {tilt: -3.797672, frames: 1}
    - {tilt: -1.642833, frames: 1}
    - {tilt: -1.338765, frames: 1}
    - {tilt: -2.308457, frames: 1}
    - {tilt: -2.590645, frames: 1}
    - {tilt: -1.169995, frames: 1}
    - {tilt: 2.513837, frames: 1}
    - {tilt: 9.944965, frames: 1}
    - {tilt: 5.796279, frames: 1}
    - {tilt: -1.036675, frames: 1}
    - {tilt: -9.549588, frames: 1}
    - {tilt: -18.627720, frames: 1}
    - {tilt: -27.014880, frames: 1}
    - {tilt: -33.435112, frames: 1}
    - {tilt: -36.897007, frames: 1}
    - {tilt: -36.899364, frames: 1}
    - {tilt: -33.227104, frames: 1}
    - {tilt: -23.810689, frames: 1}
  l_calf:
    - {tilt: 8.156383}
    - {tilt: 18.318891, frames: 1}
    - {tilt: 19.116933, frames: 1}
    - {tilt: 19.724595, frames: 1}
    - {tilt: 17.666141, frames: 1}
    - {tilt: 14.890737, frames: 1}
    - {tilt: 13.547678, frames: 1}
    - {tilt: 14.890737, frames: 1}
    - {tilt: 17.668193, frames: 1}
    - {tilt: 24.011826, frames: 1}
    - {tilt: 32.446723, frames: 1}
    - {tilt: 38.865917, frames: 1}
    - {tilt: 41.290489, frames: 1}
    - {tilt: 39.138134, frames: 1}
    - {tilt: 29.781674, frames: 1}
    - {tilt: 36.831227, frames: 1}
    - {tilt: 45.027533, frames: 1}
    - {tilt: 52.553510, frames: 1}
    - {tilt: 57.826415, frames: 1}
    - {tilt: 59.663855, frames: 1}
    - {tilt: 57.459465, frames: 1}
    - {tilt: 51.256146, frames: 1}
    - {tilt: 41.527656, frames: 1}
    - {tilt: 28.540848, frames: 1}
    - {tilt: 8.156383, frames: 1}
  l_foot:
    - {tilt: 1.654306}
    - {tilt: 0.677527, frames: 1}
    - {tilt: 4.321677, frames: 1}
    - {tilt: 0.446786, frames: 1}
    - {tilt: -2.055889, frames: 1}
    - {tilt: -4.145929, frames: 1}
    - {tilt: -6.932108, frames: 1}
    - {tilt: -11.093065, frames: 1}
    - {tilt: -16.024380, frames: 1}
    - {tilt: -20.182651, frames: 1}
    - {tilt: -21.029583, frames: 1}
    - {tilt: -18.181337, frames: 1}
    - {tilt: -13.066315, frames: 1}
    - {tilt: -8.047881, frames: 1}
    - {tilt: -3.726639, frames: 1}
    - {tilt: -7.851093, frames: 1}
    - {tilt: -12.765433, frames: 1}
    - {tilt: -17.309291, frames: 1}
    - {tilt: -20.473270, frames: 1}
    - {tilt: -21.648975, frames: 1}
    - {tilt: -20.749777, frames: 1}
    - {tilt: -18.053770, frames: 1}
    - {tilt: -13.853717, frames: 1}
    - {tilt: -8.090157, frames: 1}
    - {tilt: 1.654306, frames: 1}
  r_thigh:
    - {tilt: -1.169995}
    - {tilt: 2.513837, frames: 1}
    - {tilt: 9.944965, frames: 1}
    - {tilt: 5.796279, frames: 1}
    - {tilt: -1.036675, frames: 1}
    - {tilt: -9.549588, frames: 1}
    - {tilt: -18.627720, frames: 1}
    - {tilt: -27.014880, frames: 1}
    - {tilt: -33.435112, frames: 1}
    - {tilt: -36.897007, frames: 1}
    - {tilt: -36.899364, frames: 1}
    - {tilt: -33.227104, frames: 1}
    - {tilt: -23.810689, frames: 1}
    - {tilt: -25.996417, frames: 1}
    - {tilt: -23.438610, frames: 1}
    - {tilt: -20.171380, frames: 1}
    - {tilt: -15.610252, frames: 1}
    - {tilt: -10.744808, frames: 1}
    - {tilt: -6.615570, frames: 1}
    - {tilt: -3.797672, frames: 1}
    - {tilt: -1.642833, frames: 1}
    - {tilt: -1.338765, frames: 1}
    - {tilt: -2.308457, frames: 1}
    - {tilt: -2.590645, frames: 1}
    - {tilt: -1.169995, frames: 1}
  r_calf:
    - {tilt: 41.290489}
    - {tilt: 39.138134, frames: 1}
    - {tilt: 29.781674, frames: 1}
    - {tilt: 36.831227, frames: 1}
    - {tilt: 45.027533, frames: 1}
    - {tilt: 52.553510, frames: 1}
    - {tilt: 57.826415, frames: 1}
    - {tilt: 59.663855, frames: 1}
    - {tilt: 57.459465, frames: 1}
    - {tilt: 51.256146, frames: 1}
    - {tilt: 41.527656, frames: 1}
    - {tilt: 28.540848, frames: 1}
    - {tilt: 8.156383, frames: 1}
    - {tilt: 18.318891, frames: 1}
    - {tilt: 19.116933, frames: 1}
    - {tilt: 19.724595, frames: 1}
    - {tilt: 17.666141, frames: 1}
    - {tilt: 14.890737, frames: 1}
    - {tilt: 13.547678, frames: 1}
    - {tilt: 14.890737, frames: 1}
    - {tilt: 17.668193, frames: 1}
    - {tilt: 24.011826, frames: 1}
    - {tilt: 32.446723, frames: 1}
    - {tilt: 38.865917, frames: 1}
    - {tilt: 41.290489, frames: 1}
  r_foot:
    - {tilt: -13.066315}
    - {tilt: -8.047881, frames: 1}
    - {tilt: -3.726639, frames: 1}
    - {tilt: -7.851093, frames: 1}
    - {tilt: -12.765433, frames: 1}
    - {tilt: -17.309291, frames: 1}
    - {tilt: -20.473270, frames: 1}
    - {tilt: -21.648975, frames: 1}
    - {tilt: -20.749777, frames: 1}
    - {tilt: -18.053770, frames: 1}
    - {tilt: -13.853717, frames: 1}
    - {tilt: -8.090157, frames: 1}
    - {tilt: 1.654306, frames: 1}
    - {tilt: 0.677527, frames: 1}
    - {tilt: 4.321677, frames: 1}
    - {tilt: 0.446786, frames: 1}
    - {tilt: -2.055889, frames: 1}
    - {tilt: -4.145929, frames: 1}
    - {tilt: -6.932108, frames: 1}
    - {tilt: -11.093065, frames: 1}
    - {tilt: -16.024380, frames: 1}
    - {tilt: -20.182651, frames: 1}
    - {tilt: -21.029583, frames: 1}
    - {tilt: -18.181337, frames: 1}
    - {tilt: -13.066315, frames: 1}
  spine:   # leans forward, shoulders counter-roll
    - {roll: -4, tilt: 4}
    - {roll: 4, frames: 12, ease: 1}
    - {roll: -4, frames: 12, ease: 1}
  neck:   # keeps the head level and looking ahead
    - {roll: 4, tilt: -4}
    - {roll: -4, frames: 12, ease: 1}
    - {roll: 4, frames: 12, ease: 1}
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
