# A figure of the broken class two_roots.
figure: of_two_roots
class: two_roots
patriarch:
  name: left
