# the mistake: scripts is a mapping of figure names, not a list
choreography: scripts_not_a_mapping
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts: [wave]
