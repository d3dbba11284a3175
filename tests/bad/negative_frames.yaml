# the mistake: a negative frame count in a script entry
choreography: negative_frames
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [[wave, -10]]
