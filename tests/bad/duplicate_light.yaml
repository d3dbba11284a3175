# the mistake: two lights of one name
choreography: duplicate_light
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [-4, 6, -5]}
  - {name: key, location: [4, 6, -5]}
