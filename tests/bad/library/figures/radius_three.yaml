figure: radius_three
patriarch:
  name: plate
  extent: [0, 0.3, 0]
  radius: [0.1, 0.02, 0.1]
