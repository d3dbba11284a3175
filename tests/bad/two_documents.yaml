# the mistake: two YAML documents in one file
choreography: two_documents
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
---
choreography: second
