# Bobby, of middle height (1.75 m): a biped whose head bone is named like the
# library figure `bobby_head`, so that the articulated head replaces it
# (choreo(5) "SUBSTITUTION", the thesis section 5.1). With substitution off, the plain
# Head shape and its two button eyes stand in for it.
# Units are metres; the figure faces +z, its left side is -x.
figure: bobby
class: biped
patriarch:
  name: pelvis
  position: [0, 0.935, 0]     # hip joints: 0.44 thigh + 0.42 calf + 0.075 ankle
  extent: [0, 0.15, 0]        # the walk's reference size
  radius: 0.14
  shape: Pelvis
  color: [0.16, 0.24, 0.5]
  specular: 0.1
  children:
    - name: spine
      extent: [0, 0.36, 0]
      radius: 0.155
      shape: Torso
      color: [0.78, 0.16, 0.12]
      specular: 0.15
      children:
        - name: neck
          extent: [0, 0.08, 0]
          radius: 0.045
          color: [0.93, 0.72, 0.58]
          specular: 0.1
          children:
            - name: bobby_head
              as: head
              extent: [0, 0.23, 0]
              radius: 0.085
              shape: Head
              color: [0.93, 0.72, 0.58]
              specular: 0.1
              children:
                - {name: l_eye, position: [-0.03, 0.118, 0.074], extent: [0, 0, 0.013],
                   radius: 0.013, shape: Eye, color: [0.08, 0.06, 0.05], specular: 0.5}
                - {name: r_eye, position: [0.03, 0.118, 0.074], extent: [0, 0, 0.013],
                   radius: 0.013, shape: Eye, color: [0.08, 0.06, 0.05], specular: 0.5}
        - name: l_upperarm
          position: [-0.185, 0.32, 0]
          extent: [0, -0.29, 0]
          radius: 0.05
          rotate: {swivel: -5}
          color: [0.78, 0.16, 0.12]
          specular: 0.15
          children:
            - name: l_forearm
              extent: [0, -0.26, 0]
              radius: 0.04
              rotate: {tilt: -10}
              color: [0.93, 0.72, 0.58]
              specular: 0.1
              children:
                - {name: l_hand, extent: [0, -0.1, 0], radius: 0.045, shape: Hand,
                   color: [0.93, 0.72, 0.58], specular: 0.1}
        - name: r_upperarm
          position: [0.185, 0.32, 0]
          extent: [0, -0.29, 0]
          radius: 0.05
          rotate: {swivel: 5}
          color: [0.78, 0.16, 0.12]
          specular: 0.15
          children:
            - name: r_forearm
              extent: [0, -0.26, 0]
              radius: 0.04
              rotate: {tilt: -10}
              color: [0.93, 0.72, 0.58]
              specular: 0.1
              children:
                - {name: r_hand, extent: [0, -0.1, 0], radius: 0.045, shape: Hand,
                   color: [0.93, 0.72, 0.58], specular: 0.1}
    - name: l_thigh
      position: [-0.085, 0, 0]
      extent: [0, -0.44, 0]
      radius: 0.075
      color: [0.16, 0.24, 0.5]
      specular: 0.1
      children:
        - name: l_calf
          extent: [0, -0.42, 0]
          radius: 0.058
          color: [0.16, 0.24, 0.5]
          specular: 0.1
          children:
            - name: l_foot
              extent: [0, 0, 0.18]
              radius: 0.075
              shape: Foot
              color: [0.25, 0.15, 0.08]
              specular: 0.3
              children:   # the sole's contacts: under the heel, under the toes
                - {name: l_heel, position: [0, 0, 0], extent: [0, -0.075, -0.03], radius: 0.005,
                   color: [0.25, 0.15, 0.08]}
                - {name: l_toe, position: [0, 0, 0], extent: [0, -0.075, 0.13], radius: 0.005,
                   color: [0.25, 0.15, 0.08]}
    - name: r_thigh
      position: [0.085, 0, 0]
      extent: [0, -0.44, 0]
      radius: 0.075
      color: [0.16, 0.24, 0.5]
      specular: 0.1
      children:
        - name: r_calf
          extent: [0, -0.42, 0]
          radius: 0.058
          color: [0.16, 0.24, 0.5]
          specular: 0.1
          children:
            - name: r_foot
              extent: [0, 0, 0.18]
              radius: 0.075
              shape: Foot
              color: [0.25, 0.15, 0.08]
              specular: 0.3
              children:   # the sole's contacts: under the heel, under the toes
                - {name: r_heel, position: [0, 0, 0], extent: [0, -0.075, -0.03], radius: 0.005,
                   color: [0.25, 0.15, 0.08]}
                - {name: r_toe, position: [0, 0, 0], extent: [0, -0.075, 0.13], radius: 0.005,
                   color: [0.25, 0.15, 0.08]}
