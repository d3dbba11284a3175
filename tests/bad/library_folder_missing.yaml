# the mistake: a library folder that does not exist (librray for library)
choreography: library_folder_missing
library: [librray]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: sticky}
