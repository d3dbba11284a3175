# the mistake: a role named twice in a layer's roles
choreography: layer_role_twice
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {roles: [spine, head, spine], script: [wave]}
