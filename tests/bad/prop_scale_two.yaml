# the mistake: a prop's scale of two numbers (one, or [x, y, z])
choreography: prop_scale_two
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
props:
  - {name: cup, shape: Ball, scale: [1, 2]}
