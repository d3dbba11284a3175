# Broken on purpose: four rotation triples; a joint has at most three.
action: rotations_four
class: stick
bones:
  spine:
    - {rotations: [{roll: 10}, {tilt: 20}, {swivel: 30}, {roll: 40}], frames: 4}
