# the mistake: a colour component above 1 (0-255 thinking)
choreography: color_out_of_range
library: [library]
background: [135, 180, 230]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
