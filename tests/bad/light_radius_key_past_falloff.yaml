# the mistake: a radius key wider than the falloff of the same frame
choreography: light_radius_key_past_falloff
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - name: key
    keys:
      - {frame: 0, location: [-4, 6, -5], point_at: [0, 0, 0], radius: 10, falloff: 20}
      - {frame: 10, radius: 30, falloff: 25}
