# the mistake: the camera's location and look_at track the same bone's end
choreography: camera_tracks_one_point_twice
library: [library]
camera:
  location: {character: stan, bone: noggin}
  look_at: {character: stan, bone: noggin}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [wave]
