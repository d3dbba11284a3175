# Broken on purpose: a class with two root roles (a class is one tree).
class: two_roots
bones:
  left:
    left_hand:
  right:
    right_hand:
