# Bobby's articulated head (the thesis, section 5.1): when a character's
# figure has a bone named `bobby_head` (Bobby's head), this figure replaces
# it and runs its own script: Bobby can walk and say "hello" at once.
# Class `face`. The skull hangs from the replaced head bone at its pivot
# (the top of the neck); the face looks toward +z; its left side is -x.
figure: bobby_head
class: face
patriarch:
  name: skull
  position: [0, 0, 0]          # the pivot of the bone it replaces
  extent: [0, 0.23, 0]
  radius: 0.086
  shape: Skull
  color: [0.93, 0.72, 0.58]
  specular: 0.1
  children:
    - name: hair               # lies on the skull: same pivot, extent, radius
      extent: [0, 0.23, 0]
      position: [0, 0, 0]
      radius: 0.086
      shape: Hair
      color: [0.32, 0.19, 0.09]
      specular: 0.15
    - name: jaw                # hinged below the ears; opens with a positive tilt
      position: [0, 0.085, -0.01]
      extent: [0, -0.068, 0.072]
      radius: 0.064
      shape: Jaw
      color: [0.93, 0.72, 0.58]
      specular: 0.1
    - name: mouth              # the dark inside, seen when the jaw drops
      position: [0, 0.04, 0.04]
      extent: [0, 0.035, 0]
      radius: 0.03
      shape: Mouth
      color: [0.35, 0.06, 0.08]
      diffuse: 0.5
    - name: nose
      position: [0, 0.105, 0.082]
      extent: [0, -0.012, 0.026]
      radius: 0.017
      shape: Nose
      color: [0.92, 0.64, 0.52]
      specular: 0.1
    - name: l_eye              # eyeballs turn about their centres: roll looks
      position: [-0.031, 0.128, 0.073]   # left/right, tilt down/up
      extent: [0, 0, 0.016]
      radius: 0.016
      shape: Eye
      color: [0.97, 0.97, 0.95]
      specular: 0.6
      children:
        - {name: l_pupil, extent: [0, 0, 0.003], radius: 0.009, shape: Pupil,
           color: [0.1, 0.15, 0.3], specular: 0.8}
    - name: r_eye
      position: [0.031, 0.128, 0.073]
      extent: [0, 0, 0.016]
      radius: 0.016
      shape: Eye
      color: [0.97, 0.97, 0.95]
      specular: 0.6
      children:
        - {name: r_pupil, extent: [0, 0, 0.003], radius: 0.009, shape: Pupil,
           color: [0.1, 0.15, 0.3], specular: 0.8}
    - name: l_lid              # upper lids, open 30 degrees; a tilt of +120
      position: [-0.031, 0.128, 0.073]   # closes them
      extent: [0, 0, 0.0185]
      radius: 0.0185
      rotate: {tilt: -30}
      shape: Lid
      color: [0.9, 0.68, 0.55]
      specular: 0.1
    - name: r_lid
      position: [0.031, 0.128, 0.073]
      extent: [0, 0, 0.0185]
      radius: 0.0185
      rotate: {tilt: -30}
      shape: Lid
      color: [0.9, 0.68, 0.55]
      specular: 0.1
    - name: l_brow
      position: [-0.014, 0.158, 0.082]
      extent: [-0.034, 0.003, -0.008]
      radius: 0.0065
      shape: Brow
      color: [0.3, 0.18, 0.08]
    - name: r_brow
      position: [0.014, 0.158, 0.082]
      extent: [0.034, 0.003, -0.008]
      radius: 0.0065
      shape: Brow
      color: [0.3, 0.18, 0.08]
    - name: l_ear
      position: [-0.084, 0.09, -0.01]
      extent: [0, 0.05, 0]
      radius: 0.022
      rotate: {swivel: 8}
      shape: Ear
      color: [0.9, 0.66, 0.54]
      specular: 0.1
    - name: r_ear
      position: [0.084, 0.09, -0.01]
      extent: [0, 0.05, 0]
      radius: 0.022
      rotate: {swivel: -8}
      shape: Ear
      color: [0.9, 0.66, 0.54]
      specular: 0.1
