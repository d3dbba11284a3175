# the mistake: a figure name that is a path out of the library
choreography: figure_name_is_path
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: ../../../etc/passwd}
