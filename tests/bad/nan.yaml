# the mistake: NaN as a coordinate
choreography: nan
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    path: {at: [.nan, 0, 0]}
