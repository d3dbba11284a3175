# the mistake: a layer that starts past the frame limit (the bound written as a user writes it)
choreography: layer_start_past_limit
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {start: 20000000, script: [wave]}
