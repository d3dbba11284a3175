# A figure of the broken class mirror_role_twice.
figure: mirror_role_twice
class: mirror_role_twice
patriarch:
  name: hip
  extent: [0, 0.1, 0]
  children:
    - {name: l_leg, position: [-0.1, 0, 0], extent: [0, -0.8, 0]}
    - {name: r_leg, position: [0.1, 0, 0], extent: [0, -0.8, 0]}
