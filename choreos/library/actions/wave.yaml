# Waving with the right hand (40 frames): the right upper arm rises out to
# the side to just above level (a swivel of 100 degrees carries the hanging
# arm up toward +x, its right) and then, as a second rotation, turns forward
# about the vertical (roll -25 after the swivel): a shoulder that needs two rotations
# (choreo(5) "A SubAction"), which one roll, tilt, swivel triple cannot move that way,
# since its last rotation is the swivel. The raised arm sweeps back and forth about the
# vertical while the forearm stands up from the elbow and swings side to
# side three times, the hand flapping with it; then the arm comes down to
# rest. The head tilts toward the wave.
action: wave
class: biped
bones:
  r_upperarm:
    - {rotations: [{swivel: 100}, {roll: -25}], frames: 8, ease: 1}
    - {rotations: [{}, {roll: -10}], frames: 12, ease: 1}
    - {rotations: [{}, {roll: -25}], frames: 12, ease: 1}
    - {rotations: [{swivel: 0}, {roll: 0}], frames: 8, ease: 1}
  r_forearm:                   # relative to the upper arm: up and to and fro
    - {swivel: 55, frames: 8, ease: 1}
    - {swivel: 85, frames: 4, ease: 1}
    - {swivel: 45, frames: 4, ease: 1}
    - {swivel: 85, frames: 4, ease: 1}
    - {swivel: 45, frames: 4, ease: 1}
    - {swivel: 85, frames: 4, ease: 1}
    - {swivel: 55, frames: 4, ease: 1}
    - {swivel: 0, frames: 8, ease: 1}
  r_hand:
    - {hold: 8}
    - {swivel: 15, frames: 4, ease: 1}
    - {swivel: -15, frames: 4, ease: 1}
    - {swivel: 15, frames: 4, ease: 1}
    - {swivel: -15, frames: 4, ease: 1}
    - {swivel: 15, frames: 4, ease: 1}
    - {swivel: 0, frames: 4, ease: 1}
    - {hold: 8}
  neck:
    - {swivel: -5, roll: 6, frames: 10, ease: 1}
    - {hold: 20}
    - {swivel: 0, roll: 0, frames: 10, ease: 1}
  spine:
    - {swivel: 3, frames: 10, ease: 1}
    - {hold: 20}
    - {swivel: 0, frames: 10, ease: 1}
