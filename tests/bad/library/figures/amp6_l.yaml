# Broken on purpose: one half of amp6, where amp7 hangs.
figure: amp6_l
patriarch: {name: amp7, extent: [0, 0.1, 0]}
