# the mistake: library is a list of folders; a mapping is not one
choreography: library_not_a_list
library: {folder: library}
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
