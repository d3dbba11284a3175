# The demo vignette: four seconds on a small paved square. Three people of
# three sizes walk together from left to right (heading 90: they face +x),
# stop and turn to the camera, and Bobby, in front, waves and says "bye".
#
# One walk for all: the same libraried walkstart, walk and walkend play on
# a short man (pelvis 0.13 m), Bobby (0.15, the walk's reference size) and a
# tall man (0.17). The walk's translations (the pelvis bob) scale with each
# figure's pelvis; key-frame timing keeps them abreast: the short man takes
# a cycle (two steps) in 21 frames, Bobby in 24, the tall man in 27.
# Nobody's path says where he is: each follows his heels and toes
# (choreo(5) "A path"), so whatever foot is on the floor stays put and the body goes as
# far as his own legs carry it, at any size and timing. Only the start is given.
# The short man walks a curve (his heading turns while he walks); all three
# turn to the camera as they stop. Each turns on the ball of his foot as it
# pushes off (or on a heel as it strikes): his heading is keyed to change
# only over frames where one toe or one heel alone touches the floor, so a
# flat foot never turns on the floor (tests/slide.sh: no contact on the
# floor moves along it by more than 1e-5 a frame). The tall man leads with his right foot: walkstart and
# walkend mirrored (the biped's mirror pairs), the walk a half cycle on
# (phase 0.5, the same cycle started at the right heel); he waves with his
# left hand, the wave mirrored. Bobby stands a moment (stand, started a
# quarter into its cycle) and waves; each entry after walkend blends from
# where the one before ended, so nothing pops.
#
# Layers (choreo(5) "A layer") play actions on top of the scripts: the tall man waves
# with his right hand while he still walks (a replace layer over the right
# arm, its weight keyed from 0 to 1 and back, so the wave fades in over the
# arm's walking swing and out again), and everyone breathes (an add layer
# over the spine playing the cyclic breathe, each at his own phase; it lists
# only spine and neck, so it adds to whatever the scripts do there).
#
# Bobby's head is the library figure bobby_head, substituted for his head
# bone: it blinks, says "hello", blinks, and says "bye" on a script of its
# own while his body walks, stops and waves.
#
# The camera tracks Bobby (choreo(5) "A tracking target"): it rides with his path, each
# key with an offset of its own, rising and falling on a curve through its keys
# (interpolate: spline, choreo(5) "Animated values": no kink at a key), turns from a fixed
# point to his pelvis as he stops, and zooms from 28 mm to 45 mm.
choreography: walk
library: [library]
fps: 24
frames: 96
image: {width: 640, height: 480}
background: [0.62, 0.75, 0.9]
include: [choreo_stage.inc]
camera:                     # rides with Bobby, then aims past him at the group
  interpolate: spline
  keys:
    - frame: 0
      location: {character: bobby, offset: [3.48, 1.4, -5.0]}
      look_at: [-2.0, 1.2, 0.1]
      focal_length: 28
    - frame: 36                  # a little higher and closer mid-way
      location: {character: bobby, offset: [2.9, 1.65, -4.6]}
      look_at: [-1.2, 1.1, 0.2]
    - frame: 72                  # Bobby has stopped: so does the camera
      location: {character: bobby, offset: [2.1, 1.4, -4.114]}
      look_at: {character: bobby, offset: [0.35, -0.035, 0.786]}
      ease: 1
    - {frame: 96, focal_length: 45, ease: 1}
lights:
  - {name: sun, location: [-6, 10, -8], color: [1, 0.96, 0.88]}
  - {name: fill, location: [7, 4, -6], color: [0.32, 0.36, 0.44]}
  - {name: sky, location: [0, 14, 12], color: [0.22, 0.24, 0.28]}
characters:
  - name: tall
    figure: tall_man
    path:
      follow: [l_heel, l_toe, r_heel, r_toe]
      keys:
        - {frame: 0, at: [-2.35, 0, 1.2], heading: 90}
        - {frame: 48, heading: 90}     # turns only while one toe or heel touches:
        - {frame: 55, heading: 114}    # at two push-offs of his last walk
        - {frame: 62, heading: 114}
        - {frame: 68, heading: 135}
    scripts:
      tall_man:                  # leads with his right foot, waves with his left hand
        - {action: walkstart, mirror: true}
        - {action: walk, frames: 27, repeat: 2, phase: 0.5}
        - {action: walkend, mirror: true}
        - {action: wave, mirror: true, blend: 6}
    layers:
      # wave layer: begins (tests/diff.sh leaves it out)
      - roles: [r_upperarm]      # the right arm, forearm and hand
        start: 24
        script: [wave]
        keys:                    # faded in and out over the walk's arm swing
          - {frame: 24, weight: 0}
          - {frame: 30, weight: 1, ease: 1}
          - {frame: 56, weight: 1}
          - {frame: 64, weight: 0, ease: 1}
      # wave layer: ends
      - {roles: [spine], mode: add, script: [{action: breathe, repeat: 3, phase: 0.5}]}
  - name: bobby
    figure: bobby
    path:
      follow: [l_heel, l_toe, r_heel, r_toe]
      keys:
        - {frame: 0, at: [-2.48, 0, -0.8], heading: 90}
        - {frame: 44, heading: 90}     # turns at his last two push-offs and heel strikes
        - {frame: 48, heading: 110}
        - {frame: 49, heading: 110}
        - {frame: 50, heading: 115}
        - {frame: 56, heading: 115}
        - {frame: 60, heading: 135}
        - {frame: 61, heading: 135}
        - {frame: 62, heading: 140}
    scripts:
      bobby:                     # stops, looks about, waves
        - walkstart
        - {action: walk, repeat: 2}
        - walkend
        - {action: stand, frames: 12, phase: 0.25, blend: 4}
        - {action: wave, blend: 6}
      bobby_head: [[blink, 8, 4], hello, [blink, 8, 16], bye]
    layers:
      - {roles: [spine], mode: add, script: [{action: breathe, repeat: 3}]}
  - name: short
    figure: short_man
    path:
      follow: [l_heel, l_toe, r_heel, r_toe]
      keys:
        - {frame: 0, at: [-0.42, 0, 0], heading: 90}
        - {frame: 19, heading: 90}     # a curve, turned at two push-offs
        - {frame: 25, heading: 80}
        - {frame: 29, heading: 80}
        - {frame: 35, heading: 70}
        - {frame: 40, heading: 70}     # to the camera, at the next two
        - {frame: 46, heading: 107}
        - {frame: 50, heading: 107}
        - {frame: 57, heading: 150}
    scripts:
      short_man: [walkstart, {action: walk, frames: 21, repeat: 2}, [walkend, 18], stand]
    layers:
      - {roles: [spine], mode: add, script: [{action: breathe, frames: 28, repeat: 4, phase: 0.25}]}
