# the mistake: a contact role the class does not have (haed for head)
choreography: follow_unknown_role
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    path: {follow: [hip, haed], at: [0, 0, 0]}
