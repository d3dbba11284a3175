# Three roles in a chain: hip, spine on the hip, head on the spine.
class: stick
bones:
  hip:
    spine:
      head:
