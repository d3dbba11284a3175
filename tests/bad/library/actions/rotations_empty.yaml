# Broken on purpose: rotations with no triple at all.
action: rotations_empty
class: stick
bones:
  spine:
    - {rotations: [], frames: 4}
