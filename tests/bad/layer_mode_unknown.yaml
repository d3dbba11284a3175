# the mistake: a layer mode that is neither replace nor add
choreography: layer_mode_unknown
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {mode: multiply, script: [wave]}
