# the mistake: a layer that starts between frames
choreography: layer_start_fractional
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {start: 2.5, script: [wave]}
