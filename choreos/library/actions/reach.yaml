# Joints of two rotations (choreo(5) "A SubAction"), interpolated by slerp: the upper arm
# swings out to the side (swivel 90) and, as a second rotation, round to the
# front about the vertical (roll 90), then back part of the way; the forearm
# bends (tilt 60) and turns about its own axis (roll 30 after the bend). Each
# SubAction's rotation goes the shorter way between its ends.
action: reach
class: arm
interpolate: slerp
bones:
  upper:
    - {rotations: [{swivel: 90}, {roll: 90}], frames: 12, ease: 1}
    - {hold: 4}
    - {rotations: [{swivel: 30, tilt: -20}, {roll: -45}], frames: 8, ease: 0.5}
  fore:
    - {rotations: [{tilt: 60}, {roll: 30}], frames: 12}
    - {hold: 12}
