# From standing (the rest pose) to the start of a step: the walk's frame 0
# (12 frames). The right foot stays on the floor, flat, then rolls onto its
# toe as in the walk, while the body rocks forward over it, slowly at first
# (it travels 0.31 m at the reference size, speeding up evenly to the walk's
# speed); the left foot rolls onto its toe, lifts and swings forward to land
# on its heel. The legs are solved by tools/walk-legs.py, a pose a frame;
# translations are at the reference size (pelvis 0.15 m, legs 0.86 m).
action: walkstart
class: biped
reference: 0.15
advance: [0, 0, 0.31]
bones:
  pelvis:   # settles into the walk's bob
    - {translate: [0, 0.00000, 0]}
    - {translate: [0, -0.00082, 0], frames: 1}
    - {translate: [0, -0.00322, 0], frames: 1}
    - {translate: [0, -0.00703, 0], frames: 1}
    - {translate: [0, -0.01200, 0], frames: 1}
    - {translate: [0, -0.01779, 0], frames: 1}
    - {translate: [0, -0.02400, 0], frames: 1}
    - {translate: [0, -0.03021, 0], frames: 1}
    - {translate: [0, -0.03600, 0], frames: 1}
    - {translate: [0, -0.04097, 0], frames: 1}
    - {translate: [0, -0.04478, 0], frames: 1}
    - {translate: [0, -0.04718, 0], frames: 1}
    - {translate: [0, -0.04800, 0], frames: 1}
  l_thigh:
    - {tilt: -0.189355}
    - {tilt: -9.743563, frames: 1}
    - {tilt: -17.372318, frames: 1}
    - {tilt: -20.325996, frames: 1}
    - {tilt: -25.151059, frames: 1}
    - {tilt: -29.895447, frames: 1}
    - {tilt: -34.307050, frames: 1}
    - {tilt: -37.857218, frames: 1}
    - {tilt: -39.937112, frames: 1}
    - {tilt: -40.049040, frames: 1}
    - {tilt: -37.893269, frames: 1}
    - {tilt: -33.202443, frames: 1}
    - {tilt: -23.819518, frames: 1}
  l_calf:
    - {tilt: 0.387341}
    - {tilt: 19.255334, frames: 1}
    - {tilt: 33.410126, frames: 1}
    - {tilt: 39.612466, frames: 1}
    - {tilt: 48.214980, frames: 1}
    - {tilt: 54.190462, frames: 1}
    - {tilt: 57.390154, frames: 1}
    - {tilt: 57.548909, frames: 1}
    - {tilt: 54.538464, frames: 1}
    - {tilt: 48.450061, frames: 1}
    - {tilt: 39.484804, frames: 1}
    - {tilt: 27.508074, frames: 1}
    - {tilt: 8.173999, frames: 1}
  l_foot:
    - {tilt: -0.195822}
    - {tilt: -4.391174, frames: 1}
    - {tilt: -0.977869, frames: 1}
    - {tilt: 0.713530, frames: 1}
    - {tilt: -4.089146, frames: 1}
    - {tilt: -8.272260, frames: 1}
    - {tilt: -11.583103, frames: 1}
    - {tilt: -13.739672, frames: 1}
    - {tilt: -14.553371, frames: 1}
    - {tilt: -13.901021, frames: 1}
    - {tilt: -11.614291, frames: 1}
    - {tilt: -7.280406, frames: 1}
    - {tilt: 1.645519, frames: 1}
  r_thigh:
    - {tilt: 0}
    - {tilt: -2.293776, frames: 1}
    - {tilt: -4.233334, frames: 1}
    - {tilt: -5.746901, frames: 1}
    - {tilt: -6.756950, frames: 1}
    - {tilt: -7.179159, frames: 1}
    - {tilt: -6.920590, frames: 1}
    - {tilt: -5.875213, frames: 1}
    - {tilt: -3.912705, frames: 1}
    - {tilt: -2.641447, frames: 1}
    - {tilt: -2.730387, frames: 1}
    - {tilt: -2.657435, frames: 1}
    - {tilt: -1.169995, frames: 1}
  r_calf:
    - {tilt: 0.000000}
    - {tilt: 4.990812, frames: 1}
    - {tilt: 9.847918, frames: 1}
    - {tilt: 14.433725, frames: 1}
    - {tilt: 18.602325, frames: 1}
    - {tilt: 22.193747, frames: 1}
    - {tilt: 25.025338, frames: 1}
    - {tilt: 26.876812, frames: 1}
    - {tilt: 27.461201, frames: 1}
    - {tilt: 29.732577, frames: 1}
    - {tilt: 34.756003, frames: 1}
    - {tilt: 39.385003, frames: 1}
    - {tilt: 41.290489, frames: 1}
  r_foot:
    - {tilt: 0.000000}
    - {tilt: -2.697036, frames: 1}
    - {tilt: -5.614584, frames: 1}
    - {tilt: -8.686824, frames: 1}
    - {tilt: -11.845375, frames: 1}
    - {tilt: -15.014587, frames: 1}
    - {tilt: -18.104748, frames: 1}
    - {tilt: -21.001599, frames: 1}
    - {tilt: -23.547516, frames: 1}
    - {tilt: -24.600719, frames: 1}
    - {tilt: -22.916932, frames: 1}
    - {tilt: -18.633634, frames: 1}
    - {tilt: -13.066315, frames: 1}
  spine:   # to the walk's lean and counter-roll
    - {roll: -4, tilt: 4, frames: 12, ease: 1}
  neck:
    - {roll: 4, tilt: -4, frames: 12, ease: 1}
  l_upperarm:   # to the walk's frame 0: left arm back, right arm forward
    - {tilt: 30, frames: 12, ease: 1}
  r_upperarm:
    - {tilt: -20, frames: 12, ease: 1}
  r_forearm:
    - {hold: 4}
    - {tilt: -35, frames: 8, ease: 1}
