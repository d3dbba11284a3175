# A two-legged person, 18 bone roles. The pelvis is the patriarch: its pivot
# is between the hip joints, its extent points up to the waist. Legs and arms
# hang down (-y), the feet point forward (+z): the figure faces +z, its left
# side is -x, its right side +x.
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
    l_thigh: {l_calf: {l_foot}}
    r_thigh: {r_calf: {r_foot}}
