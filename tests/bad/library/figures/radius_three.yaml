# a radius of three numbers: a bone's radius is one number or [x, z]
figure: radius_three
patriarch:
  name: plate
  extent: [0, 0.5, 0]
  radius: [0.2, 0.01, 0.1]
