# The figure of class twin: its chains stand at x = -0.2 and +0.2.
figure: twin
class: twin
patriarch:
  name: base
  extent: [0, 0.1, 0]
  children:
    - name: l_a
      position: [-0.2, 0, 0]
      extent: [0, 1, 0]
      children:
        - {name: l_b, extent: [0, 1, 0], children: [{name: l_c, extent: [0, 1, 0]}]}
    - name: r_a
      position: [0.2, 0, 0]
      extent: [0, 1, 0]
      children:
        - {name: r_b, extent: [0, 1, 0], children: [{name: r_c, extent: [0, 1, 0]}]}
