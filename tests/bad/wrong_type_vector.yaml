# the mistake: a single number where a vector [x, y, z] goes
choreography: wrong_type_vector
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
background: 0.5
