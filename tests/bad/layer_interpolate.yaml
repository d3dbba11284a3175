# the mistake: interpolate on a layer: its weight is always linear
choreography: layer_interpolate
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [sway]
    layers:
      - {script: [wave], interpolate: spline, keys: [{frame: 0, weight: 0}, {frame: 10, weight: 1}]}
