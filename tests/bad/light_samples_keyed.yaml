# the mistake: samples inside a key: they stand beside the keys
choreography: light_samples_keyed
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - name: key
    keys:
      - {frame: 0, location: [-4, 6, -5], area: [1, 1], samples: [4, 4]}
