# A figure of the broken class mirror_unknown_role.
figure: mirror_unknown_role
class: mirror_unknown_role
patriarch:
  name: hip
  extent: [0, 0.1, 0]
  children:
    - {name: l_leg, position: [-0.1, 0, 0], extent: [0, -0.8, 0]}
    - {name: r_leg, position: [0.1, 0, 0], extent: [0, -0.8, 0]}
