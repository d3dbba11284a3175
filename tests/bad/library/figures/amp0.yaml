# Broken on purpose (with amp0 .. amp14): a level of a tree that doubles
# its bones at every level through substitution.
figure: amp0
patriarch:
  name: p
  extent: [0, 0.1, 0]
  children:
    - {name: amp0_l, extent: [-0.1, 0, 0]}
    - {name: amp0_r, extent: [0.1, 0, 0]}
