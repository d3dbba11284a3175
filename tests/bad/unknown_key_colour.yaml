# the mistake: the British spelling of a key (colour for color)
choreography: unknown_key_colour
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [-4, 6, -5], colour: [1, 0.9, 0.8]}
