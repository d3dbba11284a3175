# the mistake: a misspelled key in a SubAction of a library action (frame)
choreography: unknown_key_in_subaction
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [subaction_key_misspelled]
