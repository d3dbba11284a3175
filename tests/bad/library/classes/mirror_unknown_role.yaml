# Broken on purpose: a mirror pair names the role r_lge, which the class does not have
class: mirror_unknown_role
bones:
  hip:
    l_leg:
    r_leg:
mirror: {l_leg: r_lge}
