# The shipped robustness study (docs/studies.md): every controller variant on the paper's
# three scenarios, on plants perturbed around Table 1 — ±20 % on the friction and deadzone
# parameters, ±10 % on the link masses and the motor constants, uniform, each joint drawn on its
# own. The controller keeps its nominal model. Sample i of every cell runs on the same plant.
#   build/examples/robustness_study studies/robustness.yaml
scenarios: [sine, circle, circle_dist]
variants: all
samples_per_cell: 200
seed: 1
plant: analytic               # or simbody (about 40× slower); or a map: {backend: analytic,
                              #   friction: {sigma0: [5400, 8700]}, ...} over Table 1's values
# controller: {k1: [300, 300]}  # ControllerParams' fields over CONTROL.md's (reproduce_paper
                              # --print-params shows them all)
integrator: {scheme: rk4, step_s: 1.0e-4}
database: out/robustness.sqlite
uncertainty:
  link_mass: {uniform_percent: 10}
  motor_resistance: {uniform_percent: 10}
  motor_inductance: {uniform_percent: 10}
  motor_torque_constant: {uniform_percent: 10}
  motor_back_emf_constant: {uniform_percent: 10}
  deadzone_break_right: {uniform_percent: 20}
  deadzone_break_left: {uniform_percent: 20}
  deadzone_slope_right: {uniform_percent: 20}
  deadzone_slope_left: {uniform_percent: 20}
  friction_sigma0: {uniform_percent: 20}
  friction_sigma1: {uniform_percent: 20}
  friction_sigma2: {uniform_percent: 20}
  friction_coulomb: {uniform_percent: 20}
  friction_static: {uniform_percent: 20}
  friction_stribeck_velocity: {uniform_percent: 20}
