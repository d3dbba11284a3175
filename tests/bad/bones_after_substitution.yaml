# the mistake: a character whose figure substitutes out, level by level, to
# 98,299 bones, past the 65,536 a character may have
choreography: bones_after_substitution
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: hydra, figure: amp0}
