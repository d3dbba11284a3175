# 30 degrees of tilt on every bone.
action: tilt
class: signs
bones:
  leg: [{tilt: 30}]
  spine: [{tilt: 30}]
  nose: [{tilt: 30}]
  larm: [{tilt: 30}]
  rarm: [{tilt: 30}]
