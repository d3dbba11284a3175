# the mistake: a layer's keyed weight below 0
choreography: layer_key_weight_negative
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {roles: [spine], script: [wave], keys: [{frame: 0, weight: 0}, {frame: 10, weight: -0.25}]}
