# The worked example's figure (choreos/arm.yaml): a two-bone arm hanging from a shoulder
# one metre up. No class: the figure is a class of its own, named `arm`.
figure: arm
patriarch:
  name: upper
  position: [0, 1, 0]
  extent: [0, -0.5, 0]
  radius: 0.06
  color: [0.85, 0.55, 0.35]
  specular: 0.2
  children:
    - name: fore
      extent: [0, -0.4, 0]
      radius: 0.05
      color: [0.9, 0.7, 0.5]
      specular: 0.2
