# the mistake: the camera rides with stan, who walks onto the point it looks at at frame 5
choreography: camera_tracks_onto_look_at
library: [library]
frames: 10
camera:
  location: {character: stan, offset: [0, 1, 0]}
  look_at: [0, 1, 5]
characters:
  - name: stan
    figure: sticky
    path:
      keys:
        - {frame: 0, at: [0, 0, 0]}
        - {frame: 5, at: [0, 0, 5]}
    scripts:
      sticky: [wave]
