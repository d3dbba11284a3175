# the mistake: two scripts for one figure
choreography: script_twice
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [wave]
      sticky: [[wave, 10, 2]]
