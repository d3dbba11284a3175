# the mistake: a library figure with a YAML syntax error
choreography: library_syntax_error
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: syntax_error}
