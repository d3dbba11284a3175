# the mistake: a layer over sticky (class stick) playing grow_left, an action of class twin
choreography: layer_action_of_another_class
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {roles: [spine], script: [grow_left]}
