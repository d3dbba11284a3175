# Broken on purpose (with amp0 .. amp14): a level of a tree that doubles
# its bones at every level through substitution.
figure: amp14
patriarch:
  name: p
  extent: [0, 0.1, 0]
