# A classless figure whose bone `loner` is replaced by the library figure
# loner: its child `tip` is left out of a character (choreo(5) "SUBSTITUTION").
figure: carrier
patriarch:
  name: base
  position: [0, 1, 0]
  extent: [0, 0.5, 0]
  children:
    - name: loner
      extent: [0, 0.3, 0]
      children:
        - {name: tip, extent: [0, 0.2, 0]}
