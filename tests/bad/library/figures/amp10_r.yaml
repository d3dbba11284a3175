# Broken on purpose: one half of amp10, where amp11 hangs.
figure: amp10_r
patriarch: {name: amp11, extent: [0, 0.1, 0]}
