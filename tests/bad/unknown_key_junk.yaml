# the mistake: a key that is nothing like any known key
choreography: unknown_key_junk
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
soundtrack: theme.ogg
