# Broken on purpose: one half of amp8, where amp9 hangs.
figure: amp8_r
patriarch: {name: amp9, extent: [0, 0.1, 0]}
