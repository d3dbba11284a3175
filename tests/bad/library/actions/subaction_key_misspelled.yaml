# Broken on purpose: `frame` for frames in a SubAction.
action: subaction_key_misspelled
class: stick
bones:
  head:
    - {tilt: 20, frame: 5}
