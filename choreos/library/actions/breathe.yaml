# Breathing (32 frames, cyclic), to add on top of whatever else plays (a
# layer of mode add, choreo(5) "A layer"): the chest leans back a degree and a half as
# it fills and comes forward as it empties; the neck gives back half of it,
# so the head stays nearly level. Only spine and neck are listed, so a layer
# over the spine's subtree leaves the arms to their own actions.
action: breathe
class: biped
cyclic: true
bones:
  spine:
    - {tilt: -1.5, frames: 16, ease: 1}
    - {tilt: 0, frames: 16, ease: 1}
  neck:
    - {tilt: 0.75, frames: 16, ease: 1}
    - {tilt: 0, frames: 16, ease: 1}
