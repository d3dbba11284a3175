# the mistake: keep on an aim pin (keep gives B's children their rotation back)
choreography: pin_keep_on_aim
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: arm
    figure: arm
    pins:
      - {bone: upper, aim: [0, -1, 0], target: [0, 0, 1], keep: true}
