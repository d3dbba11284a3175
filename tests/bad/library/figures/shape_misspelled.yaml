# Broken on purpose: shape Limbb for Limb.
figure: shape_misspelled
patriarch:
  name: pole
  extent: [0, 1, 0]
  shape: Limbb
