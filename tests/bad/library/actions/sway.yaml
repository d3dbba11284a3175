# A cycle of 20 frames: the spine sways to one side and back.
action: sway
class: stick
cyclic: true
bones:
  spine:
    - {swivel: 5, frames: 10, ease: 1}
    - {swivel: 0, frames: 10, ease: 1}
