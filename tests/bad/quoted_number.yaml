# the mistake: a number in quotes, which YAML reads as a string
choreography: quoted_number
library: [library]
fps: "24"
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
