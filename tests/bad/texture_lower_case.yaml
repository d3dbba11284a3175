# the mistake: a library figure with a texture in lower case (t_skin for T_Skin)
choreography: texture_lower_case
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: texture_lower_case}
