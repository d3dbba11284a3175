# Broken on purpose: one half of amp11, where amp12 hangs.
figure: amp11_r
patriarch: {name: amp12, extent: [0, 0.1, 0]}
