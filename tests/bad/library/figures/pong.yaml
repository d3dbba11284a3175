# Broken on purpose, with ping.yaml: a cycle of substitutions.
figure: pong
patriarch:
  name: stem
  extent: [0, 1, 0]
  children:
    - {name: ping, extent: [0, 0.5, 0]}
