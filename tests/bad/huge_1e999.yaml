# the mistake: a number too large for a double (1e999)
choreography: huge_1e999
library: [library]
camera: {location: [1e999, 1, -4], look_at: [0, 1, 0]}
