# Gains for the experiment's measurement chain (docs/tuning.md): each controller variant tuned
# apart, with the same budget, on the sine and the circle under `sensors: realistic` (encoders,
# velocity estimate, current noise and ADC, one sample of delay, DAC and amplifier), on eight
# plants perturbed ±10 % around Table 1 — each with its own chain seed, the same for every
# candidate. The objective never looks at the paper's numbers: the mean over the runs of the
# joints' mean RMS error; a candidate with any run diverged is infeasible. circle_dist and
# sine_nograv are held out for validation.
#   build/examples/tune_gains studies/tune_realistic.yaml --out out/tune_realistic --validate 459
# then copy out/tune_realistic/realistic_*.yaml to studies/gains/ (reproduce_paper --tuned-gains).
variants: all
scenarios: [sine, circle]
samples_per_cell: 8
seed: 1
plant: analytic
sensors: realistic
integrator: {scheme: rk4, step_s: 1.0e-4}
database: out/tune_realistic.sqlite
uncertainty:
  link_mass: {uniform_percent: 10}
  motor_resistance: {uniform_percent: 10}
  motor_inductance: {uniform_percent: 10}
  motor_torque_constant: {uniform_percent: 10}
  motor_back_emf_constant: {uniform_percent: 10}
  deadzone_break_right: {uniform_percent: 10}
  deadzone_break_left: {uniform_percent: 10}
  deadzone_slope_right: {uniform_percent: 10}
  deadzone_slope_left: {uniform_percent: 10}
  friction_sigma0: {uniform_percent: 10}
  friction_sigma1: {uniform_percent: 10}
  friction_sigma2: {uniform_percent: 10}
  friction_coulomb: {uniform_percent: 10}
  friction_static: {uniform_percent: 10}
  friction_stribeck_velocity: {uniform_percent: 10}
# The gains that meet the chain: the filters' time constants (CONTROL.md I1), K1 (I2), the
# integral action on chi (I4), W2's adaptation and its fuzzy sets' spacing (relative: × CONTROL.md's
# per-joint values; the adaptation drifts on a quantized angle, and joint 2's sets are two
# encoder counts apart), and K2 of the sliding-mode variants (unused by AF_DSC and AF_DSC_DF).
parameters:
  - {name: controller.tau2, lower: 0.001, upper: 0.05, log: true}
  - {name: controller.tau3, lower: 0.001, upper: 0.05, log: true}
  - {name: controller.k1, lower: 1, upper: 3000, log: true}
  - {name: controller.laws.rho3.gain, lower: 1, upper: 20000, log: true}
  - {name: controller.eta_w2, lower: 0.001, upper: 2, log: true, relative: true}
  - {name: controller.fuzzy_spacing, lower: 0.5, upper: 10, log: true, relative: true}
  - {name: controller.k2, lower: 0.01, upper: 10, log: true, relative: true}
objective: {metric: rms, statistic: mean}
global: {algorithm: direct_l, evaluations: 120}
local: {algorithm: cobyla, evaluations: 80}
validate: {scenarios: [sine, circle, circle_dist, sine_nograv]}
