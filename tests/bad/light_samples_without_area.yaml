# the mistake: an area light's samples on a light without area
choreography: light_samples_without_area
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [-4, 6, -5], samples: [4, 4]}
