# the mistake: a key's ease with three numbers (a pair is [in, out])
choreography: ease_pair_three
library: [library]
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 24, location: [2, 1, -4], ease: [0, 1, 0.5]}
