# A figure without a class: it is a class of its own, named loner.
figure: loner
patriarch:
  name: pole
  extent: [0, 1, 0]
  children:
    - {name: flag, extent: [0.3, 0, 0]}
