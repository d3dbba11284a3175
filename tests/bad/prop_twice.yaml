# the mistake: two props of one name
choreography: prop_twice
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
props:
  - {name: cup, shape: Limb}
  - {name: cup, shape: Limb}
