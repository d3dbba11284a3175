# the mistake: substitute is true or false, not a word
choreography: wrong_type_bool
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    substitute: sometimes
