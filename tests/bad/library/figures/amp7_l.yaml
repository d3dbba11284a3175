# Broken on purpose: one half of amp7, where amp8 hangs.
figure: amp7_l
patriarch: {name: amp8, extent: [0, 0.1, 0]}
