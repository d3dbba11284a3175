# the mistake: an empty list of keys
choreography: keys_empty
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - name: key
    keys: []
