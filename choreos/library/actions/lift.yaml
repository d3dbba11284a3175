# The worked example's action (choreos/arm.yaml): the upper arm and the forearm each tilt
# 90 degrees in 10 frames, the forearm eased. A hanging limb with a positive tilt
# swings backward (toward -z); the arm ends pointing back, the forearm up.
action: lift
class: arm
bones:
  upper:
    - {tilt: 90, frames: 10}
  fore:
    - {tilt: 90, frames: 10, ease: 1}
