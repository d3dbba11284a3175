# the mistake: a path at the edge of the range, with a figure that stands
# five units tall on it
choreography: path_past_1e9
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: far
    figure: tower
    path: {at: [0, 999999999, 0]}
