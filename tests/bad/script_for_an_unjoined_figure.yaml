# the mistake: a script for the library figure loner, which no bone of the
# character is named after, so that it never joined the character
choreography: script_for_an_unjoined_figure
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      loner: [flap]
