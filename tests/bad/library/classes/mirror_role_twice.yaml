# Broken on purpose: r_leg is in two mirror pairs
class: mirror_role_twice
bones:
  hip:
    l_leg:
    r_leg:
mirror: {l_leg: r_leg, r_leg: hip}
