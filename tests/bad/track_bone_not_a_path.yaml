# the mistake: bone is FIGURE/BONE or BONE, not a deeper path
choreography: track_bone_not_a_path
library: [library]
camera: {location: [0, 1, -4], look_at: {character: stan, bone: stan/sticky/spine}}
characters:
  - {name: stan, figure: sticky}
