# 30 degrees of swivel on every bone.
action: swivel
class: signs
bones:
  leg: [{swivel: 30}]
  spine: [{swivel: 30}]
  nose: [{swivel: 30}]
  larm: [{swivel: 30}]
  rarm: [{swivel: 30}]
