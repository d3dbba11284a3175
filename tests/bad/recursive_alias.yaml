# the mistake: an alias used inside the node that its anchor names
choreography: recursive_alias
library: [library]
camera: &cam {location: [0, 1, -4], look_at: [0, 1, 0], sky: *cam}
