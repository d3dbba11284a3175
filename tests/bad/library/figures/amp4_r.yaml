# Broken on purpose: one half of amp4, where amp5 hangs.
figure: amp4_r
patriarch: {name: amp5, extent: [0, 0.1, 0]}
