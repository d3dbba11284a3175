# the mistake: a YAML merge key, which choreo does not support
choreography: merge_key
library: [library]
camera: &cam {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - <<: *cam
    name: key
