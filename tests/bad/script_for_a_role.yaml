# the mistake: a script for the role 'head' that sticky's bone noggin plays:
# substitution and scripts go by the bone's own name, not its role
choreography: script_for_a_role
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      head: [flap]
