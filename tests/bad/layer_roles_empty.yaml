# the mistake: an empty roles list (leaving it out drives every bone)
choreography: layer_roles_empty
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {roles: [], script: [wave]}
