# The head that replaces robo's bone robo_head.
figure: robo_head
patriarch:
  name: dome
  extent: [0, 0.25, 0]
  children:
    - {name: visor, extent: [0, 0, -0.1]}
