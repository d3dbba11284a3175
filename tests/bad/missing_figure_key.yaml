# the mistake: a character without a figure
choreography: missing_figure_key
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    scripts:
      sticky: [wave]
