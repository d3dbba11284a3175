# the mistake: a negative phase
choreography: phase_negative
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, phase: -0.25}]
