// URDF files the loader refuses, each error naming the file and the culprit (the line, the link
// or joint, the element and attribute as written).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "multibody/nominal_dynamics.h"
#include "multibody/rigid_body_arm.h"
#include "multibody/urdf_loader.h"
#include "tests/multibody/urdf_text.h"

namespace blocksim {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

void ExpectRejected(const std::string& xml, const std::vector<std::string>& fragments) {
  try {
    ParseUrdf(xml, "bad.urdf");
    ADD_FAILURE() << "accepted:\n" << xml;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("bad.urdf")) << what;
    for (const std::string& f : fragments) EXPECT_THAT(what, HasSubstr(f)) << what;
  }
}

TEST(UrdfErrors, MissingFileIsNamed) {
  EXPECT_THAT([] { LoadUrdf("/nonexistent/arm.urdf"); },
              ThrowsMessage<std::invalid_argument>(
                  AllOf(HasSubstr("/nonexistent/arm.urdf"), HasSubstr("cannot open"))));
}

TEST(UrdfErrors, AFolderIsNotAUrdfFile) {
  EXPECT_THAT([] { LoadUrdf(std::string(BLOCKSIM_MODELS_DIR)); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr(std::string(BLOCKSIM_MODELS_DIR) + ": is a folder, not a URDF file")));
}

// urdfdom reads "12,1" as 12 and "abc", "nan" or a missing <mass> as 0 kg, with a warning at most:
// every number the loader uses is read strictly, and the message names the line and attribute.
TEST(UrdfErrors, NumbersUrdfdomWouldReadAsSomethingElseAreRefused) {
  const std::string moments =
      "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>";
  auto arm = [&](const std::string& inertial) {  // line 5 holds link 'a'
    return Robot(Joint("j1", "continuous", "world", "a") + "<link name=\"a\"><inertial>" +
                 inertial + "</inertial></link>\n" + Joint("j2", "continuous", "a", "b") +
                 Link("b", 2.0, "0.1 0 0"));
  };
  ExpectRejected(arm("<mass value=\"12,1\"/>" + moments),
                 {"bad.urdf:5: link 'a': <mass value=\"12,1\">: '12,1' is not a number"});
  ExpectRejected(arm("<mass value=\"abc\"/>" + moments), {"'abc' is not a number"});
  ExpectRejected(arm("<mass value=\"nan\"/>" + moments), {"'nan' is not finite"});
  ExpectRejected(arm("<mass value=\"\"/>" + moments), {"expected 1 number, found 0"});
  ExpectRejected(arm(moments), {"bad.urdf:5: link 'a': an <inertial> without <mass value=...>"});
  ExpectRejected(arm("<mass value=\"1\"/>"), {"an <inertial> without <inertia ixx=...>"});
  ExpectRejected(arm("<origin xyz=\"0.1 0\"/><mass value=\"1\"/>" + moments),
                 {"<origin xyz=\"0.1 0\">: expected 3 numbers, found 2"});
  ExpectRejected(Robot(Joint("j1", "continuous", "world", "a", "0 0 1", "0 0 0", "0 0 0",
                             "<limit effort=\"5 Nm\" velocity=\"1\"/>") +
                       Link("a", 1.0, "0.1 0 0")),
                 {"bad.urdf:4: joint 'j1': <limit effort=\"5 Nm\">: 'Nm' is not a number"});
  ExpectRejected(
      Robot(Joint("j1", "continuous", "world", "a", "0 0 one") + Link("a", 1.0, "0.1 0 0")),
      {"joint 'j1': <axis xyz=\"0 0 one\">: 'one' is not a number"});
  ExpectRejected(arm("<mass value=\"1 2\"/>" + moments),
                 {"<mass value=\"1 2\">: expected 1 number, found 2"});
  EXPECT_NO_THROW(ParseUrdf(arm("<mass value=\" 1.5e0 \"/>" + moments), "good.urdf"));
}

// A magnitude no arm has is refused by name before Simbody's parallel-axis shifts overflow.
TEST(UrdfErrors, MagnitudesBeyondAnyArmAreNamed) {
  ExpectRejected(Robot(Joint("j1", "continuous", "world", "a") + Link("a", 1e308, "0.1 0 0")),
                 {"link 'a': mass 1", "e+308 kg is above 1000000 kg"});
  ExpectRejected(Robot(Joint("j1", "continuous", "world", "a", "0 0 1", "1e9 0 0") +
                       Link("a", 1.0, "0.1 0 0")),
                 {"joint 'j1': origin more than 1000 m from its parent's frame"});
}

TEST(UrdfErrors, MalformedXmlNamesTheLine) {
  ExpectRejected("<?xml version=\"1.0\"?>\n<robot name=\"r\">\n<link name=\"a\">\n</robot>\n",
                 {"malformed XML", "bad.urdf:"});
  ExpectRejected("not xml at all", {"malformed XML"});
  ExpectRejected("<?xml version=\"1.0\"?><notarobot/>", {"<robot>"});
}

TEST(UrdfErrors, BytesThatAreNotUtf8TextAreNamedWithTheirLine) {
  ExpectRejected(
      std::string("<?xml version=\"1.0\"?>\n<robot name=\"r\">\n<link name=\"a\xE2\"/>\n</robot>"),
      {"bad.urdf:3:", "not UTF-8"});
  ExpectRejected(std::string("<robot name=\"r\">\n<link name=\"a\"/>") + '\0' + "</robot>",
                 {"bad.urdf:2:", "not UTF-8"});
}

TEST(UrdfErrors, TreeErrorsNameTheLine) {
  ExpectRejected("<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"a\"/>\n</robot>",
                 {"bad.urdf:3:", "defined twice"});
  ExpectRejected(
      "<robot name=\"r\">\n<link name=\"a\"/>\n<joint name=\"j\" type=\"fixed\"><child "
      "link=\"a\"/></joint>\n</robot>",
      {"bad.urdf:3:", "joint 'j'", "no <parent"});
}

TEST(UrdfErrors, FloatingAndPlanarJointsAreRefused) {
  ExpectRejected(Robot(Joint("free", "floating", "world", "a") + Link("a", 1)),
                 {"joint 'free'", "floating"});
  ExpectRejected(Robot(Joint("flat", "planar", "world", "a") + Link("a", 1)),
                 {"joint 'flat'", "planar"});
}

TEST(UrdfErrors, MissingParentLinkIsNamed) {
  ExpectRejected(Robot(Joint("j", "continuous", "ghost", "a") + Link("a", 1)), {"ghost"});
}

TEST(UrdfErrors, ClosedLoopIsRefused) {
  // Link c has two parents (a and b): the tree closes a loop.
  ExpectRejected(Robot(Joint("j1", "continuous", "world", "a") + Link("a", 1, "0.1 0 0") +
                       Joint("j2", "continuous", "a", "b") + Link("b", 1, "0.1 0 0") +
                       Joint("j3", "continuous", "b", "c") + Joint("j4", "continuous", "a", "c") +
                       Link("c", 1, "0.1 0 0")),
                 {"c"});
}

TEST(UrdfErrors, NegativeMassIsNamed) {
  ExpectRejected(Robot(Joint("j", "continuous", "world", "a", "0 0 1") + Link("a", -2, "0.1 0 0")),
                 {"link 'a'", "mass -2"});
}

TEST(UrdfErrors, NonPhysicalInertiaIsNamed) {
  ExpectRejected(Robot(Joint("j", "continuous", "world", "a") +
                       Link("a", 1, "0.1 0 0",
                            "ixx=\"-0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"")),
                 {"link 'a'", "positive semi-definite"});
  ExpectRejected(Robot(Joint("j", "continuous", "world", "a") +
                       Link("a", 1, "0.1 0 0",
                            "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.5\"")),
                 {"link 'a'", "triangle inequality"});
}

TEST(UrdfErrors, JointMovingOnlyMasslessLinksIsNamed) {
  ExpectRejected(
      Robot(Joint("j1", "continuous", "world", "a") + Link("a", 1, "0.1 0 0") +
            Joint("j2", "continuous", "a", "tip", "0 0 1", "0.2 0 0") + "<link name=\"tip\"/>\n"),
      {"joint 'j2'", "massless", "singular"});
}

TEST(UrdfErrors, ZeroAxisIsNamed) {
  ExpectRejected(Robot(Joint("j", "continuous", "world", "a", "0 0 0") + Link("a", 1, "0.1 0 0")),
                 {"joint 'j'", "axis"});
}

TEST(UrdfErrors, MasslessFrameWeldedToABodyIsFine) {
  const RobotDescription robot =
      ParseUrdf(Robot(Joint("j", "continuous", "world", "a", "0 0 1") + Link("a", 1, "0.1 0 0") +
                      Joint("flange", "fixed", "a", "frame", "0 0 1", "0.2 0 0") +
                      "<link name=\"frame\"/>\n"),
                "ok.urdf");
  EXPECT_EQ(robot.num_joints(), 1);
  const RigidBodyNominalDynamics simbody(robot, Engine::kSimbody);
  EXPECT_NEAR(simbody.MassMatrix(Eigen::VectorXd::Zero(1))(0, 0), 0.01, 1e-15);  // m r²
}

TEST(UrdfErrors, RobotWithoutMovableJointIsRefusedByThePlant) {
  const RobotDescription robot =
      ParseUrdf(Robot(Joint("w", "fixed", "world", "a") + Link("a", 1)), "still.urdf");
  EXPECT_THAT(
      [&] { RigidBodyArm arm(robot, Engine::kSimbody, "arm"); },
      ThrowsMessage<std::invalid_argument>(AllOf(HasSubstr("arm"), HasSubstr("no movable joint"))));
}

}  // namespace
}  // namespace blocksim
