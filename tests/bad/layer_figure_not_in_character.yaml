# the mistake: a layer over a figure the character does not have
choreography: layer_figure_not_in_character
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {figure: twin, script: [wave]}
