# the mistake: a flow list that is never closed
choreography: yaml_unclosed_list
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [-4, 6, -5}
