# the mistake: a path that follows contacts given 'at' in a later key
choreography: follow_at_in_later_key
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    path:
      follow: [head]
      keys:
        - {frame: 0, at: [0, 0, 0], heading: 0}
        - {frame: 24, at: [1, 0, 0], heading: 90}
    scripts:
      sticky: [wave]
