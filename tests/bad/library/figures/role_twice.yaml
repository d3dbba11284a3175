# Broken on purpose: two bones play the role spine.
figure: role_twice
class: stick
patriarch:
  name: hip
  extent: [0, 0.1, 0]
  children:
    - name: spine
      extent: [0, 0.5, 0]
      children:
        - name: upper_spine
          as: spine
          extent: [0, 0.2, 0]
