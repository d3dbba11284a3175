# Broken on purpose: each bone moves 3e8 up; five of them reach 1.5e9.
action: reach_up
class: tower
bones:
  t1: [{translate: [0, 300000000, 0], frames: 10}]
  t2: [{translate: [0, 300000000, 0], frames: 10}]
  t3: [{translate: [0, 300000000, 0], frames: 10}]
  t4: [{translate: [0, 300000000, 0], frames: 10}]
  t5: [{translate: [0, 300000000, 0], frames: 10}]
