# the mistake: a library action for a misspelled role (hed for head)
choreography: unknown_role_in_action
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [role_misspelled_action]
