# Broken on purpose: `turn`, a channel choreo does not have (roll, tilt or
# swivel), in a SubAction.
action: subaction_turn
class: stick
bones:
  head:
    - {turn: 20, frames: 5}
