#include "multibody/engines.h"

#include "multibody/featherstone_engine.h"
#include "multibody/simbody_engine.h"

namespace blocksim {

const NameTable<Engine>& EngineNames() {
  static const NameTable<Engine> names = {{Engine::kSimbody, "simbody"},
                                          {Engine::kFeatherstone, "featherstone"}};
  return names;
}

Engine ParseEngine(const std::string& name) { return ParseName(EngineNames(), name, "engine"); }

std::unique_ptr<DynamicsEngine> MakeDynamicsEngine(const RobotDescription& robot, Engine engine) {
  if (engine == Engine::kSimbody) return std::make_unique<SimbodyEngine>(robot);
  return std::make_unique<FeatherstoneEngine>(robot);
}

}  // namespace blocksim
