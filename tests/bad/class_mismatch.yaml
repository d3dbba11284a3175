# the mistake: an action of class stick played by a figure of class loner
choreography: class_mismatch
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: lonnie
    figure: loner
    scripts:
      loner: [wave]
