# Broken on purpose: an interpolation choreo does not know.
action: interpolate_unknown
class: stick
interpolate: cubic
bones:
  spine:
    - {tilt: 20, frames: 4}
