# the mistake: a name that starts with a digit
choreography: name_starts_with_digit
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: 3point, location: [-4, 6, -5]}
