# Broken on purpose: shape limb, in lower case (POV-Ray identifiers of shapes
# start with a capital letter).
figure: shape_lower_case
patriarch:
  name: pole
  extent: [0, 1, 0]
  shape: limb
