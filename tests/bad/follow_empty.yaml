# the mistake: a path that follows no contact at all
choreography: follow_empty
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    path: {follow: [], heading: 90}
