# the mistake: a layer's role that class stick does not have (it has hip, spine, head)
choreography: layer_role_not_in_class
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {roles: [spin], script: [wave]}
