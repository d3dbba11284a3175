# Broken on purpose: one half of amp5, where amp6 hangs.
figure: amp5_r
patriarch: {name: amp6, extent: [0, 0.1, 0]}
