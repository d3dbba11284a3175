# Broken on purpose: shape BALL, an identifier that no file declares (Ball is).
figure: shape_upper_case
patriarch:
  name: pole
  extent: [0, 1, 0]
  shape: BALL
