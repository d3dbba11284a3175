# the mistake: a misspelled figure (stiky for sticky)
choreography: unknown_figure
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: stiky
