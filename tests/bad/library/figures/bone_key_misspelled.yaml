# Broken on purpose: `extnet` for extent.
figure: bone_key_misspelled
patriarch:
  name: pole
  extnet: [0, 1, 0]
