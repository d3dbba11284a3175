# Broken on purpose when mirrored: the left chain grows 1e5 times a bone.
action: grow_left
class: twin
bones:
  l_a: [{scale: 100000, frames: 10}]
  l_b: [{scale: 100000, frames: 10}]
  l_c: [{scale: 100000, frames: 10}]
