name: octarm
sections:            # base first; paper, Sec. VI, converted from cm to m
  - kappa: [-1.89, 2.28]     # 1/m
    length: [0.28, 0.42]     # m
    radius: 0.045            # m, assumed (not in the paper)
  - kappa: [3.27, 3.79]
    length: [0.265, 0.44]
    radius: 0.035
  - kappa: [-4.50, 8.08]
    length: [0.325, 0.535]
    radius: 0.025
