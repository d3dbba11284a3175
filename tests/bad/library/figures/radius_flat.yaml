# a radius pair with a zero half-width: each must be positive
figure: radius_flat
patriarch:
  name: plate
  extent: [0, 0.5, 0]
  radius: [0.2, 0]
