name: octarm
sections:            # base first; paper, Sec. VI, converted from cm to m
  - kappa: [-1.89, 2.28]     # 1/m
    length: [0.28, 0.42]     # m
    radius: 0.045            # m, assumed (not in the paper)
    kappa_rate: 0.5          # 1/(m s), assumed: a slow open-loop pneumatic arm
    length_rate: 0.02        # m/s, assumed
    bending_stiffness: 40    # N m^2, assumed (physics): stiffest at the base
    mass: 0.6                # kg, assumed (physics)
  - kappa: [3.27, 3.79]
    length: [0.265, 0.44]
    radius: 0.035
    kappa_rate: 0.5
    length_rate: 0.02
    bending_stiffness: 20
    mass: 0.4
  - kappa: [-4.50, 8.08]
    length: [0.325, 0.535]
    radius: 0.025
    kappa_rate: 1.0
    length_rate: 0.02
    bending_stiffness: 10
    mass: 0.25
