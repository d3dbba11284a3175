# Broken on purpose: a rest orientation of four triples.
figure: rest_four
class: stick
patriarch:
  name: hip
  extent: [0, 0.1, 0]
  rotate: [{roll: 10}, {tilt: 5}, {swivel: 2}, {roll: 1}]
  children:
    - name: spine
      extent: [0, 0.5, 0]
      children:
        - {name: head, extent: [0, 0.2, 0]}
