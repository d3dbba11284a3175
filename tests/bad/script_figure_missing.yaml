# the mistake: a script for a figure that the character does not contain
choreography: script_figure_missing
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      stickey: [wave]
