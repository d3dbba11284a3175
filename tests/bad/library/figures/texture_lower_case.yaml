# Broken on purpose: texture t_skin, in lower case (T_Skin is declared).
figure: texture_lower_case
patriarch:
  name: pole
  extent: [0, 1, 0]
  texture: t_skin
