# the mistake: follow given in a key; it is a field of the path itself
choreography: follow_in_a_key
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    path:
      keys:
        - {frame: 0, at: [0, 0, 0], follow: [head]}
