action: probe
class: probe
cyclic: true
#@action
bones:
  leg:
    - tilt: 10
      frames: 2
      #@subaction
    - rotations:
        - tilt: 5
          #@rotation
      frames: 2
