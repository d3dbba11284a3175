# Sitting down, 18 frames, from standing (the stand's rest pose) onto a seat
# whose top is 0.45 m high at the reference size (the stage's benches, for
# a figure of bobby's size: legs 5.73 times the pelvis): the hips go back
# and down along a straight line, eased, to rest a thigh's radius above the
# seat, the thighs almost level, the knees above the ankles; the feet stay
# flat where they stand (the legs solved by inverse kinematics for bobby's
# legs: tools/walk-legs.py --action sit writes them, a pose a frame), so a
# path that follows the heels and toes does not move while the figure sits.
# The chest leans forward as the hips go back (25 degrees half-way) and
# comes back to a slight lean; the arms come forward, the hands toward the
# knees (a pin puts them there: see choreos/bench.yaml). Played after the
# walk's end or a stand; the last pose holds (a script that ends with sit
# keeps the figure seated). Translations scale with the figure's pelvis.
action: sit
class: biped
reference: 0.15
advance: [0, 0, 0]
bones:
  pelvis:
    - {translate: [0, 0.00000, 0]}
    - {translate: [0, -0.00311, -0.00333], frames: 1}
    - {translate: [0, -0.01236, -0.01324], frames: 1}
    - {translate: [0, -0.02746, -0.02941], frames: 1}
    - {translate: [0, -0.04796, -0.05135], frames: 1}
    - {translate: [0, -0.07323, -0.07840], frames: 1}
    - {translate: [0, -0.10250, -0.10974], frames: 1}
    - {translate: [0, -0.13489, -0.14442], frames: 1}
    - {translate: [0, -0.16940, -0.18137], frames: 1}
    - {translate: [0, -0.20500, -0.21949], frames: 1}
    - {translate: [0, -0.24060, -0.25760], frames: 1}
    - {translate: [0, -0.27511, -0.29456], frames: 1}
    - {translate: [0, -0.30750, -0.32923], frames: 1}
    - {translate: [0, -0.33677, -0.36057], frames: 1}
    - {translate: [0, -0.36204, -0.38763], frames: 1}
    - {translate: [0, -0.38254, -0.40957], frames: 1}
    - {translate: [0, -0.39764, -0.42574], frames: 1}
    - {translate: [0, -0.40689, -0.43564], frames: 1}
    - {translate: [0, -0.41000, -0.43898], frames: 1}
  l_thigh:
    - {tilt: 0}
    - {tilt: -4.983192, frames: 1}
    - {tilt: -10.355830, frames: 1}
    - {tilt: -16.065611, frames: 1}
    - {tilt: -22.061788, frames: 1}
    - {tilt: -28.291371, frames: 1}
    - {tilt: -34.694126, frames: 1}
    - {tilt: -41.196620, frames: 1}
    - {tilt: -47.706248, frames: 1}
    - {tilt: -54.107151, frames: 1}
    - {tilt: -60.260892, frames: 1}
    - {tilt: -66.014481, frames: 1}
    - {tilt: -71.216050, frames: 1}
    - {tilt: -75.734292, frames: 1}
    - {tilt: -79.474598, frames: 1}
    - {tilt: -82.385291, frames: 1}
    - {tilt: -84.451844, frames: 1}
    - {tilt: -85.682334, frames: 1}
    - {tilt: -86.090436, frames: 1}
  l_calf:
    - {tilt: 0.000000}
    - {tilt: 9.747700, frames: 1}
    - {tilt: 19.377315, frames: 1}
    - {tilt: 28.768892, frames: 1}
    - {tilt: 37.799218, frames: 1}
    - {tilt: 46.341508, frames: 1}
    - {tilt: 54.266937, frames: 1}
    - {tilt: 61.448941, frames: 1}
    - {tilt: 67.771178, frames: 1}
    - {tilt: 73.139452, frames: 1}
    - {tilt: 77.496576, frames: 1}
    - {tilt: 80.837148, frames: 1}
    - {tilt: 83.217502, frames: 1}
    - {tilt: 84.756002, frames: 1}
    - {tilt: 85.621250, frames: 1}
    - {tilt: 86.009567, frames: 1}
    - {tilt: 86.116302, frames: 1}
    - {tilt: 86.106558, frames: 1}
    - {tilt: 86.090436, frames: 1}
  l_foot:
    - {tilt: 0.000000}
    - {tilt: -4.764507, frames: 1}
    - {tilt: -9.021485, frames: 1}
    - {tilt: -12.703281, frames: 1}
    - {tilt: -15.737430, frames: 1}
    - {tilt: -18.050136, frames: 1}
    - {tilt: -19.572811, frames: 1}
    - {tilt: -20.252321, frames: 1}
    - {tilt: -20.064930, frames: 1}
    - {tilt: -19.032301, frames: 1}
    - {tilt: -17.235684, frames: 1}
    - {tilt: -14.822666, frames: 1}
    - {tilt: -12.001452, frames: 1}
    - {tilt: -9.021710, frames: 1}
    - {tilt: -6.146652, frames: 1}
    - {tilt: -3.624277, frames: 1}
    - {tilt: -1.664458, frames: 1}
    - {tilt: -0.424225, frames: 1}
    - {tilt: 0.000000, frames: 1}
  r_thigh:
    - {tilt: 0}
    - {tilt: -4.983192, frames: 1}
    - {tilt: -10.355830, frames: 1}
    - {tilt: -16.065611, frames: 1}
    - {tilt: -22.061788, frames: 1}
    - {tilt: -28.291371, frames: 1}
    - {tilt: -34.694126, frames: 1}
    - {tilt: -41.196620, frames: 1}
    - {tilt: -47.706248, frames: 1}
    - {tilt: -54.107151, frames: 1}
    - {tilt: -60.260892, frames: 1}
    - {tilt: -66.014481, frames: 1}
    - {tilt: -71.216050, frames: 1}
    - {tilt: -75.734292, frames: 1}
    - {tilt: -79.474598, frames: 1}
    - {tilt: -82.385291, frames: 1}
    - {tilt: -84.451844, frames: 1}
    - {tilt: -85.682334, frames: 1}
    - {tilt: -86.090436, frames: 1}
  r_calf:
    - {tilt: 0.000000}
    - {tilt: 9.747700, frames: 1}
    - {tilt: 19.377315, frames: 1}
    - {tilt: 28.768892, frames: 1}
    - {tilt: 37.799218, frames: 1}
    - {tilt: 46.341508, frames: 1}
    - {tilt: 54.266937, frames: 1}
    - {tilt: 61.448941, frames: 1}
    - {tilt: 67.771178, frames: 1}
    - {tilt: 73.139452, frames: 1}
    - {tilt: 77.496576, frames: 1}
    - {tilt: 80.837148, frames: 1}
    - {tilt: 83.217502, frames: 1}
    - {tilt: 84.756002, frames: 1}
    - {tilt: 85.621250, frames: 1}
    - {tilt: 86.009567, frames: 1}
    - {tilt: 86.116302, frames: 1}
    - {tilt: 86.106558, frames: 1}
    - {tilt: 86.090436, frames: 1}
  r_foot:
    - {tilt: 0.000000}
    - {tilt: -4.764507, frames: 1}
    - {tilt: -9.021485, frames: 1}
    - {tilt: -12.703281, frames: 1}
    - {tilt: -15.737430, frames: 1}
    - {tilt: -18.050136, frames: 1}
    - {tilt: -19.572811, frames: 1}
    - {tilt: -20.252321, frames: 1}
    - {tilt: -20.064930, frames: 1}
    - {tilt: -19.032301, frames: 1}
    - {tilt: -17.235684, frames: 1}
    - {tilt: -14.822666, frames: 1}
    - {tilt: -12.001452, frames: 1}
    - {tilt: -9.021710, frames: 1}
    - {tilt: -6.146652, frames: 1}
    - {tilt: -3.624277, frames: 1}
    - {tilt: -1.664458, frames: 1}
    - {tilt: -0.424225, frames: 1}
    - {tilt: 0.000000, frames: 1}
  spine:    # leans forward as the hips go back, then sits up
    - {tilt: 0}
    - {tilt: 25, frames: 9, ease: 1}
    - {tilt: 6, frames: 9, ease: 1}
  neck:     # keeps the face level
    - {tilt: 0}
    - {tilt: -15, frames: 9, ease: 1}
    - {tilt: -4, frames: 9, ease: 1}
  l_upperarm:
    - {tilt: 0}
    - {tilt: -30, frames: 18, ease: 1}
  r_upperarm:
    - {tilt: 0}
    - {tilt: -30, frames: 18, ease: 1}
  l_forearm:
    - {tilt: 0}
    - {tilt: -45, frames: 18, ease: 1}
  r_forearm:
    - {tilt: 0}
    - {tilt: -45, frames: 18, ease: 1}
