# Standing at ease (48 frames, two seconds at 24 fps, cyclic): the rest
# pose, breathing. The chest rises and leans back a little and the shoulders
# lift, the head looks about, to its left and then to its right; every bone
# is back at rest at the end, so stand can repeat or hand over to walkstart.
action: stand
class: biped
cyclic: true
bones:
  spine:                       # breathing: a slow lean back and forth
    - {tilt: -1.5, frames: 12, ease: 1}
    - {tilt: 0, frames: 12, ease: 1}
    - {tilt: -1.5, frames: 12, ease: 1}
    - {tilt: 0, frames: 12, ease: 1}
  neck:                        # looks to its left (negative roll), then right
    - {hold: 4}
    - {roll: -12, tilt: 3, frames: 10, ease: 1}
    - {hold: 6}
    - {roll: 10, tilt: -2, frames: 14, ease: 1}
    - {hold: 4}
    - {roll: 0, tilt: 0, frames: 10, ease: 1}
  l_upperarm:                  # the shoulders lift as it breathes in
    - {swivel: -2, frames: 12, ease: 1}
    - {swivel: 0, frames: 12, ease: 1}
    - {swivel: -2, frames: 12, ease: 1}
    - {swivel: 0, frames: 12, ease: 1}
  r_upperarm:
    - {swivel: 2, frames: 12, ease: 1}
    - {swivel: 0, frames: 12, ease: 1}
    - {swivel: 2, frames: 12, ease: 1}
    - {swivel: 0, frames: 12, ease: 1}
