# the mistake: a keyed spotlight whose location, written with 6 decimals, is its point_at
choreography: light_key_rounds_onto_point_at
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - name: key
    keys:
      - {frame: 0, location: [0, 5, 0], point_at: [0, 0, 0]}
      - {frame: 10, location: [0, 0.0000001, 0]}
