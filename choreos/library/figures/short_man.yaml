# A short, stocky man (1.56 m): thick limbs, a broad chest, a big head,
# short arms. His legs keep the proportions the walk was made for (legs 5.73
# times the pelvis), so the walk's pelvis bob, scaled by his 0.13 m pelvis
# (0.87 of the reference 0.15), keeps his feet on the floor; his stride is
# 0.87 of the walk's advance, 1.137 m per cycle.
# Units are metres; the figure faces +z, its left side is -x.
figure: short_man
class: biped
patriarch:
  name: pelvis
  position: [0, 0.81, 0]      # 0.385 thigh + 0.36 calf + 0.065 ankle
  extent: [0, 0.13, 0]
  radius: 0.15
  shape: Pelvis
  color: [0.42, 0.29, 0.17]
  specular: 0.05
  children:
    - name: spine
      extent: [0, 0.32, 0]
      radius: 0.185
      shape: Torso
      color: [0.92, 0.56, 0.12]
      specular: 0.1
      children:
        - name: neck
          extent: [0, 0.06, 0]
          radius: 0.055
          color: [0.8, 0.58, 0.42]
          specular: 0.1
          children:
            - name: head
              extent: [0, 0.235, 0]
              radius: 0.095
              shape: Head
              color: [0.8, 0.58, 0.42]
              specular: 0.1
              children:
                - {name: l_eye, position: [-0.034, 0.121, 0.082], extent: [0, 0, 0.014],
                   radius: 0.014, shape: Eye, color: [0.06, 0.05, 0.04], specular: 0.5}
                - {name: r_eye, position: [0.034, 0.121, 0.082], extent: [0, 0, 0.014],
                   radius: 0.014, shape: Eye, color: [0.06, 0.05, 0.04], specular: 0.5}
        - name: l_upperarm
          position: [-0.215, 0.285, 0]
          extent: [0, -0.26, 0]
          radius: 0.06
          rotate: {swivel: -6}
          color: [0.92, 0.56, 0.12]
          specular: 0.1
          children:
            - name: l_forearm
              extent: [0, -0.23, 0]
              radius: 0.05
              rotate: {tilt: -10}
              color: [0.92, 0.56, 0.12]
              specular: 0.1
              children:
                - {name: l_hand, extent: [0, -0.09, 0], radius: 0.05, shape: Hand,
                   color: [0.8, 0.58, 0.42], specular: 0.1}
        - name: r_upperarm
          position: [0.215, 0.285, 0]
          extent: [0, -0.26, 0]
          radius: 0.06
          rotate: {swivel: 6}
          color: [0.92, 0.56, 0.12]
          specular: 0.1
          children:
            - name: r_forearm
              extent: [0, -0.23, 0]
              radius: 0.05
              rotate: {tilt: -10}
              color: [0.92, 0.56, 0.12]
              specular: 0.1
              children:
                - {name: r_hand, extent: [0, -0.09, 0], radius: 0.05, shape: Hand,
                   color: [0.8, 0.58, 0.42], specular: 0.1}
    - name: l_thigh
      position: [-0.08, 0, 0]
      extent: [0, -0.385, 0]
      radius: 0.09
      color: [0.42, 0.29, 0.17]
      specular: 0.05
      children:
        - name: l_calf
          extent: [0, -0.36, 0]
          radius: 0.068
          color: [0.42, 0.29, 0.17]
          specular: 0.05
          children:
            - name: l_foot
              extent: [0, 0, 0.156]
              radius: 0.065
              shape: Foot
              color: [0.08, 0.07, 0.07]
              specular: 0.5
              children:   # the sole's contacts: under the heel, under the toes
                - {name: l_heel, position: [0, 0, 0], extent: [0, -0.065, -0.026], radius: 0.005,
                   color: [0.08, 0.07, 0.07]}
                - {name: l_toe, position: [0, 0, 0], extent: [0, -0.065, 0.113], radius: 0.005,
                   color: [0.08, 0.07, 0.07]}
    - name: r_thigh
      position: [0.08, 0, 0]
      extent: [0, -0.385, 0]
      radius: 0.09
      color: [0.42, 0.29, 0.17]
      specular: 0.05
      children:
        - name: r_calf
          extent: [0, -0.36, 0]
          radius: 0.068
          color: [0.42, 0.29, 0.17]
          specular: 0.05
          children:
            - name: r_foot
              extent: [0, 0, 0.156]
              radius: 0.065
              shape: Foot
              color: [0.08, 0.07, 0.07]
              specular: 0.5
              children:   # the sole's contacts: under the heel, under the toes
                - {name: r_heel, position: [0, 0, 0], extent: [0, -0.065, -0.026], radius: 0.005,
                   color: [0.08, 0.07, 0.07]}
                - {name: r_toe, position: [0, 0, 0], extent: [0, -0.065, 0.113], radius: 0.005,
                   color: [0.08, 0.07, 0.07]}
