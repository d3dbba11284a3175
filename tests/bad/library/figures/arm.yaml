# The two-bone arm of choreos/arm.yaml, for the pin cases: upper hangs from a shoulder one
# metre up, fore from its end.
figure: arm
patriarch:
  name: upper
  position: [0, 1, 0]
  extent: [0, -0.5, 0]
  children:
    - name: fore
      extent: [0, -0.4, 0]
