# Broken on purpose: the role head written hed.
action: role_misspelled_action
class: stick
bones:
  spine:
    - {tilt: 10, frames: 5}
  hed:
    - {tilt: 20, frames: 5}
