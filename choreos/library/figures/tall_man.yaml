# A tall, slim man (2.0 m): long thin limbs, a narrow chest, a long neck,
# a small head. His legs keep the proportions the walk was made for (legs
# 5.73 times the pelvis), so the walk's pelvis bob, scaled by his 0.17 m
# pelvis (1.13 of the reference 0.15), keeps his feet on the floor; his
# stride is 1.13 of the walk's advance, 1.487 m per cycle.
# Units are metres; the figure faces +z, its left side is -x.
figure: tall_man
class: biped
patriarch:
  name: pelvis
  position: [0, 1.06, 0]      # 0.5 thigh + 0.475 calf + 0.085 ankle
  extent: [0, 0.17, 0]
  radius: 0.13
  shape: Pelvis
  color: [0.33, 0.34, 0.38]
  specular: 0.1
  children:
    - name: spine
      extent: [0, 0.42, 0]
      radius: 0.148
      shape: Torso
      color: [0.2, 0.52, 0.32]
      specular: 0.15
      children:
        - name: neck
          extent: [0, 0.1, 0]
          radius: 0.04
          color: [0.96, 0.8, 0.68]
          specular: 0.1
          children:
            - name: head
              extent: [0, 0.25, 0]
              radius: 0.082
              shape: Head
              color: [0.96, 0.8, 0.68]
              specular: 0.1
              children:
                - {name: l_eye, position: [-0.029, 0.128, 0.071], extent: [0, 0, 0.012],
                   radius: 0.012, shape: Eye, color: [0.1, 0.12, 0.22], specular: 0.5}
                - {name: r_eye, position: [0.029, 0.128, 0.071], extent: [0, 0, 0.012],
                   radius: 0.012, shape: Eye, color: [0.1, 0.12, 0.22], specular: 0.5}
        - name: l_upperarm
          position: [-0.178, 0.375, 0]
          extent: [0, -0.34, 0]
          radius: 0.045
          rotate: {swivel: -4}
          color: [0.2, 0.52, 0.32]
          specular: 0.15
          children:
            - name: l_forearm
              extent: [0, -0.3, 0]
              radius: 0.036
              rotate: {tilt: -10}
              color: [0.2, 0.52, 0.32]
              specular: 0.15
              children:
                - {name: l_hand, extent: [0, -0.11, 0], radius: 0.042, shape: Hand,
                   color: [0.96, 0.8, 0.68], specular: 0.1}
        - name: r_upperarm
          position: [0.178, 0.375, 0]
          extent: [0, -0.34, 0]
          radius: 0.045
          rotate: {swivel: 4}
          color: [0.2, 0.52, 0.32]
          specular: 0.15
          children:
            - name: r_forearm
              extent: [0, -0.3, 0]
              radius: 0.036
              rotate: {tilt: -10}
              color: [0.2, 0.52, 0.32]
              specular: 0.15
              children:
                - {name: r_hand, extent: [0, -0.11, 0], radius: 0.042, shape: Hand,
                   color: [0.96, 0.8, 0.68], specular: 0.1}
    - name: l_thigh
      position: [-0.095, 0, 0]
      extent: [0, -0.5, 0]
      radius: 0.07
      color: [0.33, 0.34, 0.38]
      specular: 0.1
      children:
        - name: l_calf
          extent: [0, -0.475, 0]
          radius: 0.052
          color: [0.33, 0.34, 0.38]
          specular: 0.1
          children:
            - name: l_foot
              extent: [0, 0, 0.204]
              radius: 0.085
              shape: Foot
              color: [0.1, 0.1, 0.12]
              specular: 0.5
              children:   # the sole's contacts: under the heel, under the toes
                - {name: l_heel, position: [0, 0, 0], extent: [0, -0.085, -0.034], radius: 0.005,
                   color: [0.1, 0.1, 0.12]}
                - {name: l_toe, position: [0, 0, 0], extent: [0, -0.085, 0.147], radius: 0.005,
                   color: [0.1, 0.1, 0.12]}
    - name: r_thigh
      position: [0.095, 0, 0]
      extent: [0, -0.5, 0]
      radius: 0.07
      color: [0.33, 0.34, 0.38]
      specular: 0.1
      children:
        - name: r_calf
          extent: [0, -0.475, 0]
          radius: 0.052
          color: [0.33, 0.34, 0.38]
          specular: 0.1
          children:
            - name: r_foot
              extent: [0, 0, 0.204]
              radius: 0.085
              shape: Foot
              color: [0.1, 0.1, 0.12]
              specular: 0.5
              children:   # the sole's contacts: under the heel, under the toes
                - {name: r_heel, position: [0, 0, 0], extent: [0, -0.085, -0.034], radius: 0.005,
                   color: [0.1, 0.1, 0.12]}
                - {name: r_toe, position: [0, 0, 0], extent: [0, -0.085, 0.147], radius: 0.005,
                   color: [0.1, 0.1, 0.12]}
