# The control: a good choreography of the corpus's library, which must load.
# tests/bad.sh checks it first, and uses it for the command-line cases.
choreography: control
library: [.]
frames: 24
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
include: [stage.inc, props.inc]
lights: [{name: key, location: [-4, 6, -5]}]
characters:
  - name: stan
    figure: sticky
    path: {at: [0, 0, 0], heading: 0}
    scripts:
      sticky: [wave, [wave, 10, 2]]
  - name: lonnie
    figure: loner
    scripts:
      loner: [{action: flap, repeat: 2}]
