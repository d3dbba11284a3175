# the mistake: an area light's samples below 2
choreography: light_samples_one
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [-4, 6, -5], area: [1, 1], samples: [1, 4]}
