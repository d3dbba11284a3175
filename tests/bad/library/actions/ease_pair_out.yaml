# Broken on purpose: an ease pair [in, out] with out past 1.
action: ease_pair_out
class: stick
bones:
  spine:
    - {swivel: 5, frames: 10, ease: [0, 1.5]}
