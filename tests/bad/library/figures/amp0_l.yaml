# Broken on purpose: one half of amp0, where amp1 hangs.
figure: amp0_l
patriarch: {name: amp1, extent: [0, 0.1, 0]}
