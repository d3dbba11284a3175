# Broken on purpose: the head hangs from the hip, but class stick hangs it
# from the spine.
figure: wrong_parent
class: stick
patriarch:
  name: hip
  extent: [0, 0.1, 0]
  children:
    - name: spine
      extent: [0, 0.5, 0]
    - name: head
      extent: [0, 0.2, 0]
