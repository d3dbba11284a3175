# the mistake: an ease pair whose out is 1.5
choreography: ease_pair_out_of_range
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [ease_pair_out]
