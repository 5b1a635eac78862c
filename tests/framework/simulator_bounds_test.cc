// A run that could never end is refused before it starts: events too many to count, or events
// that do not move the time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/log_sink.h"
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

// The events of a 1 µs log are countable to 1e9 s, but the log would not fit in memory: refused
// by name before anything is reserved (it ended in std::bad_alloc).
TEST(SimulatorBounds, ALogThatCannotFitInMemoryIsRefusedNamingIt) {
  DiagramBuilder b("logged");
  auto& source = b.AddSystem<ConstantSource>(Vector::Constant(2, 1.0), "one");
  auto& log = b.AddSystem<LogSink>(std::vector<std::string>{"a", "b"}, 1e-6, "log");
  b.Connect(source.get_output_port("y"), log.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  EXPECT_THAT([&] { sim.AdvanceTo(1e9); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("logged/log: this run would log 1e+15 samples of 2 values")));
}

// RK4 counts its steps per interval between events: the whole call is bounded too.
TEST(SimulatorBounds, RkFourStepsTooManyToCountAreRefusedForTheWholeCall) {
  DiagramBuilder b("decay");
  auto& x = b.AddSystem<Integrator>(Vector::Ones(1), "x");
  auto& hold = b.AddSystem<ZeroOrderHold>(1e-3, 1, "zoh");  // intervals of 10 steps
  b.Connect(x.get_output_port("y"), hold.get_input_port("u"));
  b.Connect(hold.get_output_port("y"), x.get_input_port("u"));
  auto d = b.Build();
  Simulator sim(*d);
  EXPECT_THAT([&] { sim.AdvanceTo(1e12); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("AdvanceTo(1e+12) from t = 0: 1e+16 RK4 steps of 0.0001 s")));
}

}  // namespace
}  // namespace blocksim
