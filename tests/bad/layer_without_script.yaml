# the mistake: a layer without a script
choreography: layer_without_script
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {roles: [spine], weight: 0.5}
