# Broken on purpose: one half of amp1, where amp2 hangs.
figure: amp1_r
patriarch: {name: amp2, extent: [0, 0.1, 0]}
