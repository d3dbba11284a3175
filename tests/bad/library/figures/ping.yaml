# Broken on purpose, with pong.yaml: a cycle of substitutions. Figure ping has
# a bone named pong, and figure pong has a bone named ping.
figure: ping
patriarch:
  name: base
  extent: [0, 1, 0]
  children:
    - {name: pong, extent: [0, 0.5, 0]}
