// A derivative evaluation, and a simulation step after warm-up, make no heap allocation.
// This binary replaces the global operator new to count allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "blocks/primitives/adder.h"
#include "blocks/primitives/constant_source.h"
#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "blocks/primitives/zero_order_hold.h"
#include "framework/diagram_builder.h"
#include "framework/program.h"
#include "framework/simulator.h"

namespace {
std::atomic<long> g_allocations{0};
}

// GCC flags free() on memory from `new`; here both halves are ours, so they match.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace blocksim {
namespace {

std::unique_ptr<Diagram> SampledLoop() {
  DiagramBuilder b("loop");
  auto& x = b.AddSystem<Integrator>(Vector::Ones(2), "x");
  auto& k = b.AddSystem<Gain>(Matrix::Identity(2, 2) * -1.0, "k");
  auto& zoh = b.AddSystem<ZeroOrderHold>(1e-3, 2, "zoh");
  auto& ref = b.AddSystem<ConstantSource>(Vector::Ones(2), "ref");
  auto& sum = b.AddSystem<Adder>(std::vector<double>{1, 1}, 2, "sum");
  b.Connect(x.get_output_port("y"), k.get_input_port("u"));
  b.Connect(k.get_output_port("y"), zoh.get_input_port("u"));
  b.Connect(zoh.get_output_port("y"), sum.get_input_port("u0"));
  b.Connect(ref.get_output_port("y"), sum.get_input_port("u1"));
  b.Connect(sum.get_output_port("y"), x.get_input_port("u"));
  return b.Build();
}

TEST(Allocation, DerivativeEvaluationAllocatesNothing) {
  auto d = SampledLoop();
  auto ctx = d->CreateDefaultContext();
  Vector xdot(d->program().num_continuous);
  const long before = g_allocations;
  for (int i = 0; i < 100; ++i) d->program().CalcDerivatives(*ctx, xdot.data());
  EXPECT_EQ(g_allocations - before, 0);
}

TEST(Allocation, SimulationAfterWarmUpAllocatesNothing) {
  auto d = SampledLoop();
  Simulator sim(*d);
  sim.AdvanceTo(0.01);  // integrator buffers are sized on first use
  const long before = g_allocations;
  sim.AdvanceTo(1.0);
  EXPECT_EQ(g_allocations - before, 0);
}

}  // namespace
}  // namespace blocksim
