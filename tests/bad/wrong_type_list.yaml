# the mistake: lights is a list, not a single mapping
choreography: wrong_type_list
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights: {name: key, location: [-4, 6, -5]}
