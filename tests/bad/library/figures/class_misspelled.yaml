# Broken on purpose: class stik for stick.
figure: class_misspelled
class: stik
patriarch:
  name: hip
