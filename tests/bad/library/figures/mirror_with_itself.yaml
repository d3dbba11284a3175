# A figure of the broken class mirror_with_itself.
figure: mirror_with_itself
class: mirror_with_itself
patriarch:
  name: hip
  extent: [0, 0.1, 0]
  children:
    - {name: l_leg, position: [-0.1, 0, 0], extent: [0, -0.8, 0]}
    - {name: r_leg, position: [0.1, 0, 0], extent: [0, -0.8, 0]}
