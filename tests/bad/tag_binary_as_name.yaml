# the mistake: a figure name tagged as binary data
choreography: tag_binary_as_name
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: !!binary c3RpY2t5}
