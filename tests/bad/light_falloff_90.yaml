# the mistake: a keyed spotlight whose falloff reaches 90 degrees
choreography: light_falloff_90
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - name: key
    keys:
      - {frame: 0, location: [-4, 6, -5], point_at: [0, 0, 0], falloff: 60}
      - {frame: 10, falloff: 90}
