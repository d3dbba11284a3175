# Broken on purpose: one half of amp9, where amp10 hangs.
figure: amp9_l
patriarch: {name: amp10, extent: [0, 0.1, 0]}
