# Broken on purpose: the file figures/misnamed.yaml names its figure otherwise.
figure: mis_named
patriarch:
  name: pole
