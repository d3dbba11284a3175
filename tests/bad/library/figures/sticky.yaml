# The corpus's good figure of class stick.
figure: sticky
class: stick
patriarch:
  name: hip
  position: [0, 1, 0]
  extent: [0, 0.1, 0]
  children:
    - name: spine
      extent: [0, 0.5, 0]
      children:
        - name: noggin
          as: head
          extent: [0, 0.2, 0]
          shape: Ball
          texture: T_Skin
