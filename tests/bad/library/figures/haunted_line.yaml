# Broken on purpose: its second bone's shape is declared only inside
# a line comment of ghosts.inc.
figure: haunted_line
patriarch:
  name: body
  extent: [0, 1, 0]
  shape: Solid
  children:
    - {name: spirit, extent: [0, 1, 0], shape: Ghost_line}
