# the mistake: a camera interpolated 'cubic', neither linear nor spline
choreography: track_interpolate_unknown
library: [library]
camera:
  interpolate: cubic
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 10, location: [1, 1, -4]}
characters:
  - {name: stan, figure: sticky}
