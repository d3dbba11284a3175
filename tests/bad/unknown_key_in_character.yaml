# the mistake: a misspelled key in a character (scirpts for scripts)
choreography: unknown_key_in_character
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scirpts:
      sticky: [wave]
