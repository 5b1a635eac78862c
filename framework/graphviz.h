#pragma once
#include <string>

namespace blocksim {
class System;
/// DOT text of a system: each leaf a record node listing its ports, each nested diagram a
/// cluster, each wire an edge between ports; the system's own inputs and outputs as plain nodes.
std::string MakeGraphviz(const System& system);
}  // namespace blocksim
