# Broken on purpose: `as: haed` for the role head.
figure: role_misspelled
class: stick
patriarch:
  name: hip
  extent: [0, 0.1, 0]
  children:
    - name: spine
      extent: [0, 0.5, 0]
      children:
        - name: noggin
          as: haed
          extent: [0, 0.2, 0]
