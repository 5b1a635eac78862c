#pragma once
// Shared by the binding files of the blocksim Python module (pybind11, numpy through Eigen).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <sstream>
#include <string>

#include "framework/types.h"

namespace blocksim::python {

namespace py = pybind11;
using namespace pybind11::literals;

/// The C++ object behind `object` as a shared_ptr whose deleter only drops a reference to the
/// Python object: whoever holds the pointer (a diagram, a controller's parameters) keeps the
/// Python object alive — a block written in Python keeps its methods — and Python frees both
/// once neither needs them. The object must wrap a T; None is refused naming `what`.
template <class T>
std::shared_ptr<T> SharedKeepingPythonAlive(const py::object& object, const char* what) {
  if (object.is_none()) throw py::type_error(std::string(what) + ": got None");
  T* raw = object.cast<T*>();
  PyObject* owner = object.inc_ref().ptr();
  return std::shared_ptr<T>(raw, [owner](T*) {
    py::gil_scoped_acquire gil;
    Py_DECREF(owner);
  });
}

/// A numpy copy of a vector, safe to keep.
inline py::array_t<double> Copy(ConstVectorRef v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

void BindFramework(py::module_& m);
void BindLeafSystem(py::module_& m);
void BindPrimitives(py::module_& m);
void BindActuatorsSensors(py::module_& m);
void BindMultibody(py::module_& m);
void BindControl(py::module_& m);
void BindTrajectories(py::module_& m);
void BindDiagrams(py::module_& m);
void BindAnalysis(py::module_& m);
void BindTuning(py::module_& m);

}  // namespace blocksim::python
