# the mistake: a misspelled key in a script entry (repeats for repeat)
choreography: unknown_key_in_script_entry
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: wave, repeats: 3}]
