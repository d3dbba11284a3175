choreography: probe
#@choreography
image:
  width: 64
  #@image
motion_blur:
  samples: 2
  #@motion_blur
camera:
  keys:
    - frame: 0
      location: [0, 1, -5]
      look_at:
        character: p
        #@target
      #@camera_key
  #@camera
lights:
  - location: [0, 5, -5]
    #@light
  - keys:
      - frame: 0
        location: [0, 5, -5]
        #@light_key
characters:
  - name: p
    figure: probe
    #@character
    path:
      follow: [leg]
      #@path
      keys:
        - frame: 0
          at: [0, 0, 0]
          #@path_key
    layers:
      - script: [probe]
        #@layer_map
        keys:
          - frame: 0
            weight: 1
            #@layer_key
    scripts:
      probe:
        - action: probe
          #@entry
    pins:
      - bone: leg
        target: [0, 0, 1]
        #@pin
      - bone: leg
        keys:
          - frame: 0
            target: [0, 0, 1]
            #@pin_key
props:
  - name: q
    #@prop
    attach:
      - frame: 0
        character: p
        #@attach
  - name: r
    keys:
      - frame: 0
        #@prop_key
