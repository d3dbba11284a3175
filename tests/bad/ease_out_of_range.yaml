# the mistake: ease goes from 0 to 1
choreography: ease_out_of_range
library: [library]
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 24, location: [2, 1, -4], ease: 1.5}
