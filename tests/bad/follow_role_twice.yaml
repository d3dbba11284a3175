# the mistake: a contact role named twice in follow
choreography: follow_role_twice
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    path: {follow: [head, hip, head]}
