# From the walk's frame 0 (left heel down, right foot behind on its toe)
# back to standing (12 frames): the left foot stays on the floor, rolling
# down from its heel, while the body rocks over it, slowing down evenly (it
# travels 0.31 m at the reference size); the right foot leaves on its toe,
# swings forward and lands flat beside the left one at frame 9. The legs are
# solved by tools/walk-legs.py, a pose a frame; translations are at the
# reference size (pelvis 0.15 m, legs 0.86 m).
action: walkend
class: biped
reference: 0.15
advance: [0, 0, 0.31]
bones:
  pelvis:   # rises out of the bob
    - {translate: [0, -0.04800, 0]}
    - {translate: [0, -0.04718, 0], frames: 1}
    - {translate: [0, -0.04478, 0], frames: 1}
    - {translate: [0, -0.04097, 0], frames: 1}
    - {translate: [0, -0.03600, 0], frames: 1}
    - {translate: [0, -0.03021, 0], frames: 1}
    - {translate: [0, -0.02400, 0], frames: 1}
    - {translate: [0, -0.01779, 0], frames: 1}
    - {translate: [0, -0.01200, 0], frames: 1}
    - {translate: [0, -0.00703, 0], frames: 1}
    - {translate: [0, -0.00322, 0], frames: 1}
    - {translate: [0, -0.00082, 0], frames: 1}
    - {translate: [0, 0.00000, 0], frames: 1}
  l_thigh:
    - {tilt: -23.810689}
    - {tilt: -26.681045, frames: 1}
    - {tilt: -25.884903, frames: 1}
    - {tilt: -24.879177, frames: 1}
    - {tilt: -22.896760, frames: 1}
    - {tilt: -20.364844, frames: 1}
    - {tilt: -17.513336, frames: 1}
    - {tilt: -14.491905, frames: 1}
    - {tilt: -11.408924, frames: 1}
    - {tilt: -8.349370, frames: 1}
    - {tilt: -5.384998, frames: 1}
    - {tilt: -2.580897, frames: 1}
    - {tilt: 0, frames: 1}
  l_calf:
    - {tilt: 8.156383}
    - {tilt: 19.355620, frames: 1}
    - {tilt: 22.719846, frames: 1}
    - {tilt: 26.343884, frames: 1}
    - {tilt: 27.459850, frames: 1}
    - {tilt: 26.876812, frames: 1}
    - {tilt: 25.025338, frames: 1}
    - {tilt: 22.193747, frames: 1}
    - {tilt: 18.602325, frames: 1}
    - {tilt: 14.433725, frames: 1}
    - {tilt: 9.847918, frames: 1}
    - {tilt: 4.990812, frames: 1}
    - {tilt: 0.000000, frames: 1}
  l_foot:
    - {tilt: 1.654306}
    - {tilt: 0.325424, frames: 1}
    - {tilt: 3.165058, frames: 1}
    - {tilt: -1.464708, frames: 1}
    - {tilt: -4.563089, frames: 1}
    - {tilt: -6.511968, frames: 1}
    - {tilt: -7.512001, frames: 1}
    - {tilt: -7.701841, frames: 1}
    - {tilt: -7.193401, frames: 1}
    - {tilt: -6.084355, frames: 1}
    - {tilt: -4.462921, frames: 1}
    - {tilt: -2.409915, frames: 1}
    - {tilt: 0.000000, frames: 1}
  r_thigh:
    - {tilt: -1.143187}
    - {tilt: 1.925131, frames: 1}
    - {tilt: 7.224193, frames: 1}
    - {tilt: 2.501796, frames: 1}
    - {tilt: -4.235125, frames: 1}
    - {tilt: -11.335010, frames: 1}
    - {tilt: -16.822145, frames: 1}
    - {tilt: -18.925609, frames: 1}
    - {tilt: -16.584927, frames: 1}
    - {tilt: -8.349370, frames: 1}
    - {tilt: -5.384998, frames: 1}
    - {tilt: -2.580897, frames: 1}
    - {tilt: 0, frames: 1}
  r_calf:
    - {tilt: 41.248199}
    - {tilt: 40.166784, frames: 1}
    - {tilt: 34.673961, frames: 1}
    - {tilt: 42.891613, frames: 1}
    - {tilt: 50.100991, frames: 1}
    - {tilt: 53.921649, frames: 1}
    - {tilt: 52.681746, frames: 1}
    - {tilt: 45.852782, frames: 1}
    - {tilt: 33.728782, frames: 1}
    - {tilt: 14.433725, frames: 1}
    - {tilt: 9.847918, frames: 1}
    - {tilt: 4.990812, frames: 1}
    - {tilt: 0.000000, frames: 1}
  r_foot:
    - {tilt: -13.105012}
    - {tilt: -8.503457, frames: 1}
    - {tilt: -5.898154, frames: 1}
    - {tilt: -11.175970, frames: 1}
    - {tilt: -16.643050, frames: 1}
    - {tilt: -20.581263, frames: 1}
    - {tilt: -21.864978, frames: 1}
    - {tilt: -20.149990, frames: 1}
    - {tilt: -15.361294, frames: 1}
    - {tilt: -6.084355, frames: 1}
    - {tilt: -4.462921, frames: 1}
    - {tilt: -2.409915, frames: 1}
    - {tilt: 0.000000, frames: 1}
  spine:   # from the walk's lean back to upright
    - {roll: -4, tilt: 4}
    - {roll: 0, tilt: 0, frames: 12, ease: 1}
  neck:
    - {roll: 4, tilt: -4}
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
