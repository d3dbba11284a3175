action: flap
class: loner
bones:
  flag:
    - {roll: 90, frames: 12}
