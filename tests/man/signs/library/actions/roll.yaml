# 30 degrees of roll on every bone.
action: roll
class: signs
bones:
  leg: [{roll: 30}]
  spine: [{roll: 30}]
  nose: [{roll: 30}]
  larm: [{roll: 30}]
  rarm: [{roll: 30}]
