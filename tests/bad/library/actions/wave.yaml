action: wave
class: stick
bones:
  head:
    - {tilt: 30, frames: 10, ease: 1}
    - {tilt: 0, frames: 10}
  spine:
    - {hold: 5}
    - {swivel: 10, frames: 5}
