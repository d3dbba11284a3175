# the mistake: a misspelled action (wvae for wave)
choreography: unknown_action
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [wave, wvae]
