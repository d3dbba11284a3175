# the mistake: an attach entry names a bone but not whose
choreography: prop_attach_bone_alone
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: arm, figure: arm}
props:
  - name: cup
    shape: Ball
    attach:
      - {frame: 0, bone: fore}
