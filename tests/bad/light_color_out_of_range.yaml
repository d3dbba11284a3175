# the mistake: a light brighter than 1000
choreography: light_color_out_of_range
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights: [{location: [-4, 6, -5], color: [1, 2000, 1]}]
