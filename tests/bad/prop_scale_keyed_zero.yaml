# the mistake: a prop's scale keyed to 0, a prop shrunk away (POV-Ray cannot scale by 0)
choreography: prop_scale_keyed_zero
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
props:
  - name: cup
    shape: Ball
    keys:
      - {frame: 0, scale: 1}
      - {frame: 8, scale: 0}
