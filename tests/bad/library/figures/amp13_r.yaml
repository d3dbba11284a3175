# Broken on purpose: one half of amp13, where amp14 hangs.
figure: amp13_r
patriarch: {name: amp14, extent: [0, 0.1, 0]}
