# the mistake: a contact whose bone substitution leaves out (tip hangs below
# the bone loner, which the library figure loner replaces)
choreography: follow_role_substituted_away
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: carl
    figure: carrier
    path: {follow: [loner, tip]}
