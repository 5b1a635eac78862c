// libFuzzer target for the URDF loader (urdfdom, then our checks): any bytes must give a
// validated RobotDescription or a std::invalid_argument naming the problem, never a crash, a
// hang or UB. Seeded with models/*.urdf.
//   scripts/test.sh fuzz        (builds with clang, runs 60 s from the seeds)
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "multibody/urdf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const blocksim::RobotDescription robot = blocksim::ParseUrdf(text, "fuzz.urdf");
    // What the Simbody side relies on: every joint's links exist, movable axes are unit vectors.
    for (const auto& joint : robot.joints) {
      if (!robot.FindLink(joint.parent) || !robot.FindLink(joint.child)) __builtin_trap();
      if (joint.is_movable()) {
        const double norm =
            std::sqrt(joint.axis[0] * joint.axis[0] + joint.axis[1] * joint.axis[1] +
                      joint.axis[2] * joint.axis[2]);
        if (!(std::abs(norm - 1) <= 1e-9)) __builtin_trap();
      }
    }
    if (robot.links.size() != robot.joints.size() + 1) __builtin_trap();  // a tree
  } catch (const std::invalid_argument&) {
    // a rejected file: the expected outcome for most inputs
  }
  return 0;
}
