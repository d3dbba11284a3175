# Broken on purpose: two bones named arm.
figure: duplicate_bone
patriarch:
  name: body
  extent: [0, 1, 0]
  children:
    - {name: arm, extent: [0.5, 0, 0]}
    - {name: arm, extent: [-0.5, 0, 0]}
