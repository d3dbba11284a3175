# Broken on purpose: one half of amp2, where amp3 hangs.
figure: amp2_r
patriarch: {name: amp3, extent: [0, 0.1, 0]}
