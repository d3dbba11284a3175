# the mistake: a pin's target tracks a character that is not in the choreography
choreography: pin_unknown_character
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: arm
    figure: arm
    pins:
      - bone: fore
        keys:
          - {frame: 0, target: [0.3, 0.5, 0]}
          - {frame: 10, target: {character: amr, bone: fore}}
  - name: other
    figure: arm
