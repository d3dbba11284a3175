# the mistake: a byte that is not UTF-8 (Latin-1 \xe9 in a name)
choreography: café
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
