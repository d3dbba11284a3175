# Bones at rest in the figure's own frame (it faces +z, its right is +x),
# all from one pivot: a hanging leg, an upright spine, a forward nose and
# arms held out to the left (-x) and to the right (+x).
figure: signs
patriarch:
  name: root
  position: [0, 2, 0]
  visible: false
  children:
    - {name: leg, position: [0, 0, 0], extent: [0, -1, 0]}
    - {name: spine, position: [0, 0, 0], extent: [0, 1, 0]}
    - {name: nose, position: [0, 0, 0], extent: [0, 0, 1]}
    - {name: larm, position: [0, 0, 0], extent: [-1, 0, 0]}
    - {name: rarm, position: [0, 0, 0], extent: [1, 0, 0]}
