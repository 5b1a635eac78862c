#pragma once
// The description of a planar serial arm with pin joints and point masses at the link tips
// (the paper's eq. 67 model), and the Scorbot's values from Table 1 (CONTROL.md 2.1, 2.6).
// Angles are measured from the horizontal x axis; gravity points along −y.
#include <string>
#include <vector>

#include "framework/fields.h"
#include "multibody/robot_description.h"

namespace blocksim {

struct ArmLink {
  double length_m = 0;
  double mass_kg = 0;  // point mass at the link's tip

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("length_m", length_m, "m", Limits::Positive());
    a->Visit("mass_kg", mass_kg, "kg", Limits::Positive());
  }
};

struct ArmModel {
  std::vector<ArmLink> links;
  double payload_kg = 0;  // extra point mass at the tip of the last link (plant only)
  double gravity_m_s2 = 9.81;

  /// Table 1: m1 = 12.1 kg, m2 = 3.59 kg, L1 = 0.30 m, L2 = 0.41 m, g = 9.81 m/s².
  static ArmModel ScorbotPaper();
  /// Throws std::invalid_argument naming the field and its value (`who` prefixes the message).
  void Validate(const std::string& who) const;
  int num_joints() const { return static_cast<int>(links.size()); }
  /// Mass at the tip of link j, payload included on the last link.
  double tip_mass_kg(int j) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("links", links);
    a->Visit("payload_kg", payload_kg, "kg", Limits::NonNegative());
    a->Visit("gravity_m_s2", gravity_m_s2, "m/s^2", Limits::NonNegative());
  }
};

/// The arm as a rigid-body tree: root link "base", joints "joint1" … about z (pins in the x–y
/// plane), link j a point mass at (L_j, 0, 0) of its frame with no rotational inertia, the
/// payload on the last, gravity (0, −g, 0). Validates the arm first.
RobotDescription PlanarArmDescription(const ArmModel& arm);

}  // namespace blocksim
