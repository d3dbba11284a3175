# the mistake: a prop's scale with a component of 0 (POV-Ray cannot scale by 0)
choreography: prop_scale_zero
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
props:
  - {name: cup, shape: Ball, scale: [1, 0, 1]}
