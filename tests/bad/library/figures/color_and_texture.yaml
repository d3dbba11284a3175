# Broken on purpose: a bone with both a color and a texture.
figure: color_and_texture
patriarch:
  name: pole
  extent: [0, 1, 0]
  color: [1, 0, 0]
  texture: T_Skin
