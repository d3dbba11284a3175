# the mistake: a library figure's bone with both a color and a texture
choreography: color_and_texture
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: color_and_texture}
