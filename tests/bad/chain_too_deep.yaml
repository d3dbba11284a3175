# the mistake: a library figure with a chain of bones 65 deep (at most 64)
choreography: chain_too_deep
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: snake, figure: deep_chain}
