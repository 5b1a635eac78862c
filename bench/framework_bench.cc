// Framework overhead: one derivative evaluation of a ring of N (Gain -> Integrator) pairs.
// Per leaf the maths is one multiply or one copy, so the time per leaf is the framework's cost.
//   build/bench/framework_bench
#include <benchmark/benchmark.h>

#include "blocks/primitives/gain.h"
#include "blocks/primitives/integrator.h"
#include "framework/context.h"
#include "framework/diagram_builder.h"
#include "framework/program.h"

using namespace blocksim;

namespace {

std::unique_ptr<Diagram> MakeRing(int pairs) {
  DiagramBuilder builder("ring");
  const InputPort* first_input = nullptr;
  const OutputPort* previous = nullptr;
  for (int i = 0; i < pairs; ++i) {
    auto& gain = builder.AddSystem<Gain>(-0.5, 1, "gain" + std::to_string(i));
    auto& integrator =
        builder.AddSystem<Integrator>(Vector::Constant(1, 1.0), "int" + std::to_string(i));
    if (previous == nullptr) first_input = &gain.get_input_port("u");
    else builder.Connect(*previous, gain.get_input_port("u"));
    builder.Connect(gain.get_output_port("y"), integrator.get_input_port("u"));
    previous = &integrator.get_output_port("y");
  }
  builder.Connect(*previous, *first_input);  // the loop passes through state: no algebraic loop
  return builder.Build();
}

void BM_DerivativeEvaluation(benchmark::State& state) {
  const int pairs = static_cast<int>(state.range(0));
  auto diagram = MakeRing(pairs);
  auto context = diagram->CreateDefaultContext();
  const Program& program = diagram->program();
  Vector xdot(program.num_continuous);
  for (auto _ : state) {
    program.CalcDerivatives(*context, xdot.data());
    benchmark::DoNotOptimize(xdot.data());
    benchmark::ClobberMemory();
  }
  const double leaves = 2.0 * pairs;
  state.counters["leaves"] = leaves;
  state.counters["ns_per_leaf"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * leaves, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DerivativeEvaluation)->Arg(1)->Arg(10)->Arg(100)->Arg(1000);

}  // namespace

BENCHMARK_MAIN();
