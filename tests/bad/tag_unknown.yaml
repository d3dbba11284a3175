# the mistake: a local tag, which choreo does not read
choreography: tag_unknown
library: [library]
camera: {location: [0, 1, -4], look_at: !point [0, 1, 0]}
