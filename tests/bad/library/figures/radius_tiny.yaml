# a radius above 0 that 6 decimals would write as 0
figure: radius_tiny
patriarch:
  name: rod
  extent: [0, 0.5, 0]
  radius: 0.0000004
