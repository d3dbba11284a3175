# Broken on purpose: a scale of 0 would make POV-Ray's matrix singular.
action: scale_zero
class: stick
bones:
  head:
    - {scale: 0, frames: 5}
