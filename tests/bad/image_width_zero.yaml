# the mistake: an image 0 pixels wide
choreography: image_width_zero
library: [library]
image: {width: 0, height: 480}
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
