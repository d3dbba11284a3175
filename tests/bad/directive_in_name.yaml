# the mistake: a POV-Ray directive smuggled into the choreography's name
choreography: "x\n#fopen F \"/etc/passwd\" read"
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
