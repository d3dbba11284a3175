# The bench vignette: five and a half seconds at the stage's left bench
# (choreo-stage(5): centre x = -1.2, seat top y = 0.45, front edge z = 3.72,
# facing the camera, heading 180). Bobby walks in from the right, turns to
# the camera on his last steps, steps back to the bench and sits; his hands
# come to his knees. He picks up the newspaper lying beside him on the seat
# and reads it. The tall man walks past and waves; Bobby looks up at him,
# and back to his paper.
#
# Both follow their heels and toes (choreo(5) "A path"). Bobby's heading changes only
# over frames where one toe or one heel alone touches the floor (he turns on
# the ball of his foot as it pushes off, and on his heel as it strikes), so
# no flat foot turns on the floor; walkend and walkstart played reversed
# step him back. His start is where that walk, measured back from the spot
# in front of the bench where his ankles stand to sit (x = -1.2 -+ 0.085,
# z = 3.46), begins. sit (the library's, its legs solved for the feet to
# stay where they stand) brings his hips onto the seat. Nothing is tuned by
# hand to meet a target: every hand and foot that must be somewhere is
# pinned there (choreo(5) "A pin"), in order:
#   - both calves (two-bone, `keep`): the ankles where they stand, the feet
#     flat, from the frame he stands there (weight 1 from frame 60);
#   - the left forearm: the wrist on the left knee (a target that tracks his
#     own thigh's end), the weight rising while he sits;
#   - the right forearm (`keep`): the right knee, its weight falling to 0 as
#     a second pin on it rises to 1 (frames 80-90), the hand pinned to the
#     paper lying on the seat; that pin then lifts it up in front of him
#     (104), while a replace layer plays read over the arm so that the hand
#     turns the paper toward him;
#   - the head (an aim): at the paper, then at the tall man's head (his
#     target tracks the passer-by), and back; an add layer plays look over
#     the chest and neck meanwhile.
# The paper is a prop (choreo(5) "A prop"): from frame 92, when the hand is on it, it
# rides the right hand, keeping where it was. The tall man waves with his
# left hand, toward Bobby, on a replace layer over his left arm (the wave
# mirrored) faded in and out by weight keys, while his scripts walk on.
choreography: bench
library: [library]
fps: 24
frames: 132
image: {width: 640, height: 480}
background: [0.62, 0.75, 0.9]
include: [choreo_stage.inc]
camera:
  location: [0.9, 1.35, 0.3]
  look_at: [-1.25, 0.8, 3.4]
  focal_length: 40
lights:
  - {name: key, location: [3, 7, -2], point_at: [-1.2, 0.6, 3.6], radius: 18, falloff: 30,
     tightness: 10, color: [1, 0.95, 0.85]}
  - {name: sky, location: [-2, 6, -4], area: [3, 3], samples: [4, 4], color: [0.45, 0.5, 0.6]}
characters:
  - name: bobby
    figure: bobby
    path:
      follow: [l_heel, l_toe, r_heel, r_toe]
      keys:
        - {frame: 0, at: [-0.036025, 0, 3.275041], heading: 270}
        - {frame: 21, heading: 270}
        - {frame: 24, heading: 202.5}
        - {frame: 25, heading: 202.5}
        - {frame: 26, heading: 180}
    scripts:
      bobby: [walk, walkend, {action: walkend, reverse: true}, {action: walkstart, reverse: true}, sit]
    layers:
      - roles: [r_upperarm]      # lifts the paper to read it
        start: 90
        script: [read]
        keys:
          - {frame: 90, weight: 0}
          - {frame: 102, weight: 1, ease: 1}
      - roles: [spine]           # turns toward the passer-by, on top of the sit
        mode: add
        start: 104
        script: [{action: look, mirror: true}]
    pins:
      - bone: l_calf             # the feet stay where they stand
        keep: true
        keys:
          - {frame: 59, target: [-1.115, 0.075, 3.46], weight: 0}
          - {frame: 60, weight: 1}
      - bone: r_calf
        keep: true
        keys:
          - {frame: 59, target: [-1.285, 0.075, 3.46], weight: 0}
          - {frame: 60, weight: 1}
      - bone: l_forearm          # the left hand comes to the left knee
        keys:
          - {frame: 62, target: {character: bobby, bone: l_thigh, offset: [0, 0.09, 0.07]}, pole: [-0.5, 0.9, 3.9], weight: 0}
          - {frame: 76, weight: 1, ease: 1}
      - bone: r_forearm          # the right hand to the right knee, until it goes
        keep: true               # for the paper
        keys:
          - {frame: 62, target: {character: bobby, bone: r_thigh, offset: [0, 0.09, 0.07]}, pole: [-1.9, 0.9, 3.9], weight: 0}
          - {frame: 76, weight: 1, ease: 1}
          - {frame: 80, weight: 1}
          - {frame: 90, weight: 0, ease: 1}
      - bone: r_forearm          # to the paper, a rising weight; then it lifts it
        keep: true
        keys:
          - {frame: 80, target: [-1.62, 0.5, 3.82], pole: [-1.9, 0.9, 3.9], weight: 0}
          - {frame: 90, weight: 1, ease: 1}
          - {frame: 92, target: [-1.62, 0.5, 3.82]}
          - {frame: 104, target: [-1.32, 0.92, 3.5], ease: 1}
      - bone: bobby_head         # looks at his paper, up at the passer-by, back
        aim: [0, 0, 1]
        keys:
          - {frame: 84, target: [-1.62, 0.47, 3.9], weight: 0}
          - {frame: 92, weight: 1, ease: 1}
          - {frame: 94, target: {character: bobby, bone: r_hand}}
          - {frame: 106, target: {character: bobby, bone: r_hand}}
          - {frame: 112, target: {character: tall, bone: head}, ease: 1}
          - {frame: 122, target: {character: tall, bone: head}}
          - {frame: 128, target: {character: bobby, bone: r_hand}, ease: 1}
  - name: tall
    figure: tall_man
    path:
      follow: [l_heel, l_toe, r_heel, r_toe]
      at: [-7.4, 0, 2.75]
      heading: 90
    scripts:
      tall_man: [{action: walk, frames: 27, repeat: 5}]
    layers:
      - roles: [l_upperarm]      # waves to Bobby with his left hand as he passes
        start: 92
        script: [{action: wave, mirror: true}]
        keys:
          - {frame: 92, weight: 0}
          - {frame: 98, weight: 1, ease: 1}
          - {frame: 124, weight: 1}
          - {frame: 131, weight: 0, ease: 1}
props:
  - name: paper
    shape: Newspaper
    color: [0.92, 0.91, 0.86]
    at: [-1.72, 0.45, 3.9]
    rotate: {swivel: 0}
    attach:
      - {frame: 92, character: bobby, bone: r_hand}
