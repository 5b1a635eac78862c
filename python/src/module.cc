// The blocksim Python module: one flat namespace with the C++ names (python/blocksim imports it).
#include "python/src/bindings.h"

PYBIND11_MODULE(_blocksim, m) {
  using namespace blocksim::python;
  m.doc() = "blocksim: systems diagrams in C++, composed and run from Python";
  BindFramework(m);
  BindLeafSystem(m);
  BindPrimitives(m);
  BindActuatorsSensors(m);
  BindMultibody(m);
  BindControl(m);
  BindTrajectories(m);
  BindDiagrams(m);
  BindAnalysis(m);
  BindTuning(m);
}
