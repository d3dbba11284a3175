class: probe
bones:
  root:
    leg:
#@class
