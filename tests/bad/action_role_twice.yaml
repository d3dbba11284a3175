# the mistake: an action lists one bone role twice
choreography: action_role_twice
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [role_twice]
