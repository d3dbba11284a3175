# A figure of class twin on two legs 122 km long: each step takes its path
# about 122 km further (tests/bad/follow_path_past_limit.yaml).
figure: strider
class: twin
patriarch:
  name: base
  extent: [0, 0.1, 0]
  children:
    - name: l_a
      position: [-0.2, 0, 0]
      extent: [0, -121200, 0]
      children:
        - {name: l_b, extent: [0, -1, 0], children: [{name: l_c, extent: [0, -1, 0]}]}
    - name: r_a
      position: [0.2, 0, 0]
      extent: [0, -121200, 0]
      children:
        - {name: r_b, extent: [0, -1, 0], children: [{name: r_c, extent: [0, -1, 0]}]}
