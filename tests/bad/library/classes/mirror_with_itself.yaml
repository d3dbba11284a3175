# Broken on purpose: l_leg is paired with itself
class: mirror_with_itself
bones:
  hip:
    l_leg:
    r_leg:
mirror: {l_leg: l_leg}
