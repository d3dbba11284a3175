# the mistake: the followed path strides past 1e9 near frame 526,000
choreography: follow_path_past_limit
library: [library]
frames: 600000
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: strider
    path: {follow: [l_c, r_c]}
    scripts:
      strider: [{action: stride, repeat: 30000}]
