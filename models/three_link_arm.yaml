# models/three_link_arm.urdf's actuators and gains: urdf_tracking reads this file beside the URDF
# (or --params FILE). What is not written here is the paper's (PaperActuatorsAndGains: joint 1
# takes Table 1's joint-1 motor, deadzone and friction and CONTROL.md 4.10's joint-1 gains, every
# other joint those of joint 2). `urdf_tracking --urdf models/three_link_arm.urdf --print-params`
# prints every value in force.
#
# The wrist pitch (joint 3) gets its own drive: the paper's joint-2 friction on the wrist's
# 0.0035 kg m² would give a viscous time constant M/σ2 of 0.3 ms, shorter than the 1 ms sample,
# which no sampled compensation can follow. Its drive is joint 2's scaled by
# k = M33(0) / M22 = 0.0058065400784451 (the wrist's inertia over the paper's elbow's, m2 L2²):
# every torque (friction, deadzone) scales by k, the winding's R and L by 1/k (the same L/R), so
# that the wrist's dynamics in acceleration units, the ones the gains are designed in, are the
# elbow's. The laws whose rate reads φ = g_nᵀ s (∝ 1/k) on an estimate ∝ k get their gain scaled
# by k², the B̂ bounds by k; their bounds and initial values follow CONTROL.md 4.9 around the
# wrist's nominal values.
plant:
  motor: &motor
    inductance_h: [0.0006292, 0.0006292, 0.10836057126957513]  # [H]
    resistance_ohm: [0.8294, 0.8294, 142.83893485534904]  # [ohm]
  deadzone: &deadzone
    break_right: [0.28, 0.25, 0.0014516350196112874]  # [Nm]
    break_left: [-0.28, -0.25, -0.0014516350196112874]  # [Nm]
  friction: &friction
    coulomb_nm: [0.061, 0.06, 0.00034839240470670895]  # [Nm]
    static_nm: [0.063, 0.0648, 0.00037626379708324565]  # [Nm]
    sigma0: [5400, 8700, 50.5168986824728]  # [Nm/rad]
    sigma1: [5.4, 6.2, 0.036000548486359925]  # [Nm s/rad]
    sigma2: [10.2, 10.8, 0.06271063284720761]  # [Nm s/rad]
controller:
  # The controller's nominal actuators are the plant's.
  motor: *motor
  deadzone: *deadzone
  friction: *friction
  laws:
    sigma0:
      gain: [-1e+06, -1e+06, -33.7159076825898]
      lower: [2700, 4350, 25.2584493412364]
      upper: [10800, 17400, 101.0337973649456]
      initial: [5400, 8700, 50.5168986824728]
    sigma1:
      gain: [-1000, -1000, -0.0337159076825898]
      lower: [2.7, 3.1, 0.018000274243179962]
      upper: [10.8, 12.4, 0.07200109697271985]
      initial: [5.4, 6.2, 0.036000548486359925]
    sigma2:
      gain: [-1000, -1000, -0.0337159076825898]
      lower: [5.1, 5.4, 0.031355316423603806]
      upper: [20.4, 21.6, 0.12542126569441522]
      initial: [10.2, 10.8, 0.06271063284720761]
    b_right:
      gain: [-10, -10, -0.00033715907682589804]
      upper: [0.5, 0.5, 0.0029032700392225747]
      initial: [0.28, 0.25, 0.0014516350196112874]
    b_left:
      gain: [-10, -10, -0.00033715907682589804]
      lower: [-0.5, -0.5, -0.0029032700392225747]
      initial: [-0.28, -0.25, -0.0014516350196112874]
