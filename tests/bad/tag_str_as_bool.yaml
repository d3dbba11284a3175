# the mistake: true tagged as a string, where a yes or no is read
choreography: tag_str_as_bool
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: sticky, substitute: !!str true}
