# the mistake: a vector of 2 numbers
choreography: short_vector
library: [library]
camera:
  location: [0, 1]
  look_at: [0, 1, 0]
