# the mistake: each bone of a chain moves 3e8, each move in range, but down
# the chain they add up past 1e9
choreography: translate_chain_past_1e9
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: jack
    figure: tower
    scripts:
      tower: [reach_up]
