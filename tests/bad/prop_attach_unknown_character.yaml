# the mistake: a prop attached to a character the choreography does not have
choreography: prop_attach_unknown_character
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: arm, figure: arm}
props:
  - name: cup
    shape: Ball
    attach:
      - {frame: 0, character: arm, bone: fore}
      - {frame: 5, character: amr, bone: fore}
