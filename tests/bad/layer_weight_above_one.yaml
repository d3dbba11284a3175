# the mistake: a layer's weight above 1
choreography: layer_weight_above_one
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {roles: [spine], script: [wave], weight: 1.5}
