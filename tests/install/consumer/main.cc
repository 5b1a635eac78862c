// An outside project: ẋ = −x from the installed blocksim, checked against e^(−1).
#include <blocksim/framework/diagram_builder.h>
#include <blocksim/framework/simulator.h>
#include <blocksim/blocks/primitives/gain.h>
#include <blocksim/blocks/primitives/integrator.h>

#include <cmath>
#include <cstdio>

int main() {
  blocksim::DiagramBuilder builder("decay");
  auto& x = builder.AddSystem<blocksim::Integrator>(blocksim::Vector::Ones(1), "x");
  auto& k = builder.AddSystem<blocksim::Gain>(-1.0, 1, "k");
  builder.Connect(x.get_output_port("y"), k.get_input_port("u"));
  builder.Connect(k.get_output_port("y"), x.get_input_port("u"));
  auto diagram = builder.Build();
  blocksim::Simulator sim(*diagram);
  sim.AdvanceTo(1.0);
  const double err = std::abs(sim.get_context().continuous_state()[0] - std::exp(-1.0));
  std::printf("x(1) error %.3g\n", err);
  return err < 1e-10 ? 0 : 1;
}
