# the mistake: an include named like the NAME.ini the run writes beside its frames
choreography: include_named_like_ini
library: [library]
include: [include_named_like_ini.ini]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
