# the mistake: every bone of a chain scales by 1000, so the last one's
# numbers reach 1e15 in the scene text
choreography: scale_chain_past_1e9
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: babel
    figure: tower
    scripts:
      tower: [grow_each]
