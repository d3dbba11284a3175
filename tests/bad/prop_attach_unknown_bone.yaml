# the mistake: a prop attached to a bone the character's figure does not have
choreography: prop_attach_unknown_bone
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: arm, figure: arm}
props:
  - name: cup
    shape: Ball
    attach:
      - {frame: 0, character: arm, bone: hand}
