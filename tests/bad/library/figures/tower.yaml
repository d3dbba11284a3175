# A chain of five bones, for the cases that scale or move it far.
figure: tower
patriarch:
  name: t1
  extent: [0, 1, 0]
  children:
    - name: t2
      extent: [0, 1, 0]
      children:
        - name: t3
          extent: [0, 1, 0]
          children:
            - name: t4
              extent: [0, 1, 0]
              children:
                - {name: t5, extent: [0, 1, 0]}
