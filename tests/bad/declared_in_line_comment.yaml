# the mistake: a shape that an include file declares only inside a
# line comment
choreography: declared_in_line
library: [library]
include: [ghosts.inc]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: casper, figure: haunted_line}
