# the mistake: phase on wave, which is not marked cyclic
choreography: phase_not_cyclic
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: wave, phase: 0.5}]
