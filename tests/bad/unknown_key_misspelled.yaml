# the mistake: a misspelled top-level key (frmaes for frames)
choreography: unknown_key_misspelled
library: [library]
frmaes: 24
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
