figure: probe
class: probe
#@figure
patriarch:
  name: root
  position: [0, 1, 0]
  extent: [0, 0.2, 0]
  #@bone
  rotate:
    tilt: 0
    #@rotate
  children:
    - name: leg
      extent: [0, -0.5, 0]
