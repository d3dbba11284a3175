# the mistake: a list tagged as a mapping
choreography: tag_map_on_list
library: !!map [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
