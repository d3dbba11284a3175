# the mistake: a script entry of 0 frames and no hold
choreography: zero_span
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [wave, [wave, 0]]
