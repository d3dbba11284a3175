# the mistake: a coordinate written 010 (octal 8 to YAML 1.1)
choreography: leading_zero_in_vector
library: [library]
camera: {location: [0, 1, -010], look_at: [0, 1, 0]}
