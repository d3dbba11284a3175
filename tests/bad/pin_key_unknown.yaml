# the mistake: keep inside a pin's key (keep is not keyed)
choreography: pin_key_unknown
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: arm
    figure: arm
    pins:
      - bone: fore
        keys:
          - {frame: 0, target: [0.3, 0.5, 0]}
          - {frame: 10, target: [0.3, 0.6, 0], keep: true}
