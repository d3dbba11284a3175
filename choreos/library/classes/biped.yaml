# A two-legged person, 22 bone roles. The pelvis is the patriarch: its pivot
# is between the hip joints, its extent points up to the waist. Legs and arms
# hang down (-y), the feet point forward (+z): the figure faces +z, its left
# side is -x, its right side +x. Each foot has a heel and a toe: thin bones
# from the ankle down to the sole, under the heel and under the toes, whose
# ends are the points a path follows (`follow: [l_heel, l_toe, ...]`).
class: biped
bones:
  pelvis:
    spine:
      neck:
        head:
          l_eye:
          r_eye:
      l_upperarm: {l_forearm: {l_hand}}
      r_upperarm: {r_forearm: {r_hand}}
    l_thigh: {l_calf: {l_foot: {l_heel, l_toe}}}
    r_thigh: {r_calf: {r_foot: {r_heel, r_toe}}}
# Left and right (choreo(5) "A script entry", mirror): a mirrored play gives each role
# what the action gives its partner, reflected through the figure's x = 0 plane.
mirror:
  l_eye: r_eye
  l_upperarm: r_upperarm
  l_forearm: r_forearm
  l_hand: r_hand
  l_thigh: r_thigh
  l_calf: r_calf
  l_foot: r_foot
  l_heel: r_heel
  l_toe: r_toe
