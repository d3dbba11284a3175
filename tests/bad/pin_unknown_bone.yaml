# the mistake: a pin on a bone the character's figure does not have
choreography: pin_unknown_bone
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: arm
    figure: arm
    pins:
      - {bone: forearm, target: [0.3, 0.5, 0]}
