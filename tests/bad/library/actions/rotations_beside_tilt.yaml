# Broken on purpose: tilt beside rotations: the first triple holds it.
action: rotations_beside_tilt
class: stick
bones:
  spine:
    - {rotations: [{roll: 10}, {swivel: 30}], tilt: 20, frames: 4}
