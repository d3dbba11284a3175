# Two chains of three bones on a base, mirror images of each other.
class: twin
bones:
  base:
    l_a: {l_b: {l_c}}
    r_a: {r_b: {r_c}}
mirror: {l_a: r_a, l_b: r_b, l_c: r_c}
