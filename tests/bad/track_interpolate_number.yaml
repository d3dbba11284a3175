# the mistake: a camera interpolated 1, a number, neither linear nor spline
choreography: track_interpolate_number
library: [library]
camera:
  interpolate: 1
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 10, location: [1, 1, -4]}
characters:
  - {name: stan, figure: sticky}
