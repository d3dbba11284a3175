# the mistake: a library figure with a texture that no included file declares
choreography: unknown_texture
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: texture_unknown}
