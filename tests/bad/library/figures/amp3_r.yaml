# Broken on purpose: one half of amp3, where amp4 hangs.
figure: amp3_r
patriarch: {name: amp4, extent: [0, 0.1, 0]}
