# the mistake: a library action interpolates 'cubic'
choreography: interpolate_unknown
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [interpolate_unknown]
