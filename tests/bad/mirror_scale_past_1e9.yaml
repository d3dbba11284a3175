# the mistake: the left chain's growth, mirrored, is the right chain's, and
# its last bone reaches 1e15 in the scene text
choreography: mirror_scale_past_1e9
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: giant
    figure: twin
    scripts:
      twin: [{action: grow_left, mirror: true}]
