# Broken on purpose: its second bone's shape is declared only inside
# a string of ghosts.inc.
figure: haunted_string
patriarch:
  name: body
  extent: [0, 1, 0]
  shape: Solid
  children:
    - {name: spirit, extent: [0, 1, 0], shape: Ghost_string}
