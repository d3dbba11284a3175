# the mistake: a misspelled key in a bone of a library figure (extnet)
choreography: unknown_key_in_bone
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: bone_key_misspelled}
