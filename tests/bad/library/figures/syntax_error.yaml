# Broken on purpose: a flow list that is never closed.
figure: syntax_error
patriarch:
  name: pole
  extent: [0, 1, 0
  radius: 0.1
