# A figure whose bone `robo_head` is replaced by the library figure robo_head
# (its bones then robo_head/dome and robo_head/visor).
figure: robo
patriarch:
  name: body
  position: [0, 1, 0]
  extent: [0, 0.6, 0]
  children:
    - {name: robo_head, extent: [0, 0.3, 0]}
