# A cycle of 20 frames: the legs of a twin swing in turn, the one swung
# forward lifted.
action: stride
class: twin
cyclic: true
bones:
  l_a:
    - {tilt: -30, translate: [0, 0, 0], frames: 10}
    - {tilt: 30, translate: [0, 0.5, 0], frames: 10}
  r_a:
    - {tilt: 30, translate: [0, 0.5, 0], frames: 10}
    - {tilt: -30, translate: [0, 0, 0], frames: 10}
