# the mistake: a library figure with two bones of one name
choreography: duplicate_bone_name
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: duplicate_bone}
