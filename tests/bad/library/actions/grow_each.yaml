# Broken on purpose: each bone of the chain grows 1000 times; down five bones
# that is 1e15, past what the scene text may hold.
action: grow_each
class: tower
bones:
  t1: [{scale: 1000, frames: 10}]
  t2: [{scale: 1000, frames: 10}]
  t3: [{scale: 1000, frames: 10}]
  t4: [{scale: 1000, frames: 10}]
  t5: [{scale: [1, 1000, 1], frames: 10}]
