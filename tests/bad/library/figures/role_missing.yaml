# Broken on purpose: no bone plays the role head.
figure: role_missing
class: stick
patriarch:
  name: hip
  extent: [0, 0.1, 0]
  children:
    - name: spine
      extent: [0, 0.5, 0]
