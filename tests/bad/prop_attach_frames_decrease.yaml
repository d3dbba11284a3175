# the mistake: attach frames that do not increase
choreography: prop_attach_frames_decrease
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: arm, figure: arm}
props:
  - name: cup
    shape: Ball
    attach:
      - {frame: 10, character: arm, bone: fore}
      - {frame: 10}
