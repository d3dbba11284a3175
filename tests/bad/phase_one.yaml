# the mistake: phase 1 (a phase is at least 0 and less than 1)
choreography: phase_one
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, phase: 1}]
