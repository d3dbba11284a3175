# the mistake: a figure that no library has, nothing like any that it has
choreography: unknown_figure_junk
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: dragon
