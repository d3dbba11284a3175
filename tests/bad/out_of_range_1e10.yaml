# the mistake: a finite number past choreo's limit of 1e9
choreography: out_of_range_1e10
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights: [{name: key, location: [-4, 1e10, -5]}]
