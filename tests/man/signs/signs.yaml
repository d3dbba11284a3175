# One character per angle, and one turned by its heading alone.
camera: {location: [0, 1, -5], look_at: [0, 1, 0]}
characters:
  - {name: roll, figure: signs, scripts: {signs: [[roll, 1]]}}
  - {name: tilt, figure: signs, scripts: {signs: [[tilt, 1]]}}
  - {name: swivel, figure: signs, scripts: {signs: [[swivel, 1]]}}
  - {name: heading, figure: signs, path: {heading: 30}}
