# the mistake: a script entry list of 4 items ([ACTION, FRAMES, HOLD] at most)
choreography: script_entry_too_long
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [[wave, 10, 2, 3]]
