# the mistake: a hold of 09, which YAML 1.1 does not read as a number at all
choreography: leading_zero_not_octal
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [[wave, 10, 09]]
