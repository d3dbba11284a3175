# the mistake: a fixed weight beside a layer's weight keys
choreography: layer_weight_beside_keys
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {script: [wave], weight: 1, keys: [{frame: 0, weight: 0}]}
