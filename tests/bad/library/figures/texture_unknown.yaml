# Broken on purpose: no included file declares T_Gold.
figure: texture_unknown
patriarch:
  name: pole
  extent: [0, 1, 0]
  texture: T_Gold
