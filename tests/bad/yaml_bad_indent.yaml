# the mistake: a key indented less than its siblings
choreography: yaml_bad_indent
library: [library]
camera:
    location: [0, 1, -4]
  look_at: [0, 1, 0]
