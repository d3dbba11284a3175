# Broken on purpose: a chain of bones 65 deep, one more than the limit.
figure: deep_chain
patriarch:
  name: c1
  extent: [0, 0.01, 0]
  children:
    - name: c2
      extent: [0, 0.01, 0]
      children:
        - name: c3
          extent: [0, 0.01, 0]
          children:
            - name: c4
              extent: [0, 0.01, 0]
              children:
                - name: c5
                  extent: [0, 0.01, 0]
                  children:
                    - name: c6
                      extent: [0, 0.01, 0]
                      children:
                        - name: c7
                          extent: [0, 0.01, 0]
                          children:
                            - name: c8
                              extent: [0, 0.01, 0]
                              children:
                                - name: c9
                                  extent: [0, 0.01, 0]
                                  children:
                                    - name: c10
                                      extent: [0, 0.01, 0]
                                      children:
                                        - name: c11
                                          extent: [0, 0.01, 0]
                                          children:
                                            - name: c12
                                              extent: [0, 0.01, 0]
                                              children:
                                                - name: c13
                                                  extent: [0, 0.01, 0]
                                                  children:
                                                    - name: c14
                                                      extent: [0, 0.01, 0]
                                                      children:
                                                        - name: c15
                                                          extent: [0, 0.01, 0]
                                                          children:
                                                            - name: c16
                                                              extent: [0, 0.01, 0]
                                                              children:
                                                                - name: c17
                                                                  extent: [0, 0.01, 0]
                                                                  children:
                                                                    - name: c18
                                                                      extent: [0, 0.01, 0]
                                                                      children:
                                                                        - name: c19
                                                                          extent: [0, 0.01, 0]
                                                                          children:
                                                                            - name: c20
                                                                              extent: [0, 0.01, 0]
                                                                              children:
                                                                                - name: c21
                                                                                  extent: [0, 0.01, 0]
                                                                                  children:
                                                                                    - name: c22
                                                                                      extent: [0, 0.01, 0]
                                                                                      children:
                                                                                        - name: c23
                                                                                          extent: [0, 0.01, 0]
                                                                                          children:
                                                                                            - name: c24
                                                                                              extent: [0, 0.01, 0]
                                                                                              children:
                                                                                                - name: c25
                                                                                                  extent: [0, 0.01, 0]
                                                                                                  children:
                                                                                                    - name: c26
                                                                                                      extent: [0, 0.01, 0]
                                                                                                      children:
                                                                                                        - name: c27
                                                                                                          extent: [0, 0.01, 0]
                                                                                                          children:
                                                                                                            - name: c28
                                                                                                              extent: [0, 0.01, 0]
                                                                                                              children:
                                                                                                                - name: c29
                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                  children:
                                                                                                                    - name: c30
                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                      children:
                                                                                                                        - name: c31
                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                          children:
                                                                                                                            - name: c32
                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                              children:
                                                                                                                                - name: c33
                                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                                  children:
                                                                                                                                    - name: c34
                                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                                      children:
                                                                                                                                        - name: c35
                                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                                          children:
                                                                                                                                            - name: c36
                                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                                              children:
                                                                                                                                                - name: c37
                                                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                                                  children:
                                                                                                                                                    - name: c38
                                                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                                                      children:
                                                                                                                                                        - name: c39
                                                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                                                          children:
                                                                                                                                                            - name: c40
                                                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                                                              children:
                                                                                                                                                                - name: c41
                                                                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                                                                  children:
                                                                                                                                                                    - name: c42
                                                                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                                                                      children:
                                                                                                                                                                        - name: c43
                                                                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                                                                          children:
                                                                                                                                                                            - name: c44
                                                                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                                                                              children:
                                                                                                                                                                                - name: c45
                                                                                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                                                                                  children:
                                                                                                                                                                                    - name: c46
                                                                                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                                                                                      children:
                                                                                                                                                                                        - name: c47
                                                                                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                                                                                          children:
                                                                                                                                                                                            - name: c48
                                                                                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                                                                                              children:
                                                                                                                                                                                                - name: c49
                                                                                                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                                                                                                  children:
                                                                                                                                                                                                    - name: c50
                                                                                                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                                                                                                      children:
                                                                                                                                                                                                        - name: c51
                                                                                                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                                                                                                          children:
                                                                                                                                                                                                            - name: c52
                                                                                                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                                                                                                              children:
                                                                                                                                                                                                                - name: c53
                                                                                                                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                                                                                                                  children:
                                                                                                                                                                                                                    - name: c54
                                                                                                                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                                                                                                                      children:
                                                                                                                                                                                                                        - name: c55
                                                                                                                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                                                                                                                          children:
                                                                                                                                                                                                                            - name: c56
                                                                                                                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                                                                                                                              children:
                                                                                                                                                                                                                                - name: c57
                                                                                                                                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                                                                                                                                  children:
                                                                                                                                                                                                                                    - name: c58
                                                                                                                                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                                                                                                                                      children:
                                                                                                                                                                                                                                        - name: c59
                                                                                                                                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                                                                                                                                          children:
                                                                                                                                                                                                                                            - name: c60
                                                                                                                                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                                                                                                                                              children:
                                                                                                                                                                                                                                                - name: c61
                                                                                                                                                                                                                                                  extent: [0, 0.01, 0]
                                                                                                                                                                                                                                                  children:
                                                                                                                                                                                                                                                    - name: c62
                                                                                                                                                                                                                                                      extent: [0, 0.01, 0]
                                                                                                                                                                                                                                                      children:
                                                                                                                                                                                                                                                        - name: c63
                                                                                                                                                                                                                                                          extent: [0, 0.01, 0]
                                                                                                                                                                                                                                                          children:
                                                                                                                                                                                                                                                            - name: c64
                                                                                                                                                                                                                                                              extent: [0, 0.01, 0]
                                                                                                                                                                                                                                                              children:
                                                                                                                                                                                                                                                                - name: c65
                                                                                                                                                                                                                                                                  extent: [0, 0.01, 0]
