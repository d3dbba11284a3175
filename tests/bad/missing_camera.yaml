# the mistake: no camera
choreography: missing_camera
library: [library]
lights: [{name: key, location: [-4, 6, -5]}]
