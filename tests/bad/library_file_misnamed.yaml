# the mistake: figures/misnamed.yaml names its figure mis_named
choreography: library_file_misnamed
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: misnamed}
