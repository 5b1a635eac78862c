# The robustness study of the 3-joint arm (models/three_link_arm.urdf with its parameter file
# models/three_link_arm.yaml; docs/studies.md): every controller variant on the paper's sine on
# every joint, on plants perturbed around the file's values — ±10 % on each link's mass (its
# inertia scaled with it) and on the motor constants, ±20 % on the friction and deadzone
# parameters, uniform, each joint drawn on its own. The controller keeps its nominal model.
#   build/examples/robustness_study studies/three_link_robustness.yaml
robot: models/three_link_arm.urdf
scenarios: [sine]
variants: all
samples_per_cell: 200
seed: 1
plant: featherstone           # or simbody (about 12x slower); or a map: {engine: featherstone,
                              #   friction: {sigma0: [...]}, ...} over the robot's parameter file
integrator: {scheme: rk4, step_s: 1.0e-4}
database: out/three_link_robustness.sqlite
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
