# the mistake: a channel that is no channel (turn) in a SubAction: with no
# close key, the message lists the keys allowed there
choreography: unknown_channel_in_subaction
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [subaction_turn]
