// A run that could never end is refused before it starts: events too many to count, or events
// that do not move the time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/zero_order_hold.h"
#include "framework/diagram_builder.h"
#include "framework/simulator.h"

namespace blocksim {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::unique_ptr<Diagram> HeldConstant(double period_s) {
  DiagramBuilder b("held");
  auto& source = b.AddSystem<ConstantSource>(Vector::Constant(1, 1.0), "one");
  auto& hold = b.AddSystem<ZeroOrderHold>(period_s, 1, "zoh");
  b.Connect(source.get_output_port("y"), hold.get_input_port("u"));
  return b.Build();
}

TEST(SimulatorBounds, EventsTooManyToCountAreRefusedNamingTheBlock) {
  auto d = HeldConstant(1e-3);
  Simulator sim(*d);
  EXPECT_THAT([&] { sim.AdvanceTo(1e15); },
              ThrowsMessage<std::invalid_argument>(HasSubstr(
                  "AdvanceTo(1e+15) from t = 0: the events of 'held/zoh' every 0.001 s number "
                  "1e+18 by then, more than the 2^53")));
  sim.AdvanceTo(0.01);  // nothing ran; the simulator is still usable
  EXPECT_DOUBLE_EQ(sim.get_context().time(), 0.01);
}

TEST(SimulatorBounds, EventsThatDoNotMoveTheTimeAreRefused) {
  auto d = HeldConstant(5e-324);
  auto context = d->CreateDefaultContext();
  context->set_time(3);
  Simulator sim(*d, std::move(context));
  EXPECT_THAT([&] { sim.AdvanceTo(3.001); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("the events of 'held/zoh' every 4.94065645841e-324 s do not move the "
                            "time there")));
}

}  // namespace
}  // namespace blocksim
