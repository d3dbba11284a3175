# Broken on purpose: one half of amp12, where amp13 hangs.
figure: amp12_l
patriarch: {name: amp13, extent: [0, 0.1, 0]}
