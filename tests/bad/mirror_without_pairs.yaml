# the mistake: mirror on an action of class stick, which names no mirror pairs
choreography: mirror_without_pairs
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: wave, mirror: true}]
