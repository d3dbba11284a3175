# the mistake: a prop whose shape no included file declares
choreography: prop_unknown_shape
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
props:
  - {name: cup, shape: Mug, at: [0, 1, 0]}
