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
#include <type_traits>

#include "framework/types.h"

namespace blocksim::python {

namespace py = pybind11;
using namespace pybind11::literals;

/// The deleter of a shared_ptr made by SharedKeepingPythonAlive: it only drops a reference to
/// the Python object that owns the C++ one.
struct DropPythonOwner {
  PyObject* owner;
  void operator()(const void*) const {
    py::gil_scoped_acquire gil;
    Py_DECREF(owner);
  }
};

/// The C++ object behind `object` as a shared_ptr whose deleter only drops a reference to the
/// Python object: whoever holds the pointer (a diagram, a controller's parameters) keeps the
/// Python object alive — a block written in Python keeps its methods — and Python frees both
/// once neither needs them. The object must wrap a T; None is refused naming `what`.
template <class T>
std::shared_ptr<T> SharedKeepingPythonAlive(const py::object& object, const char* what) {
  if (object.is_none()) throw py::type_error(std::string(what) + ": got None");
  T* raw = object.cast<T*>();
  return std::shared_ptr<T>(raw, DropPythonOwner{object.inc_ref().ptr()});
}

/// A Python object for what `shared` points to that keeps it alive as long as the Python object
/// lives, whoever else lets go of it: the Python owner it came from, or else a reference tied to
/// a copy of `shared`. (A plain reference would dangle once the C++ holder is reassigned:
/// `p.model = p.model` freed the model it then pointed to.)
template <class T>
py::object SharedReference(const std::shared_ptr<T>& shared) {
  if (!shared) return py::none();
  if (const auto* python = std::get_deleter<DropPythonOwner>(shared))
    return py::reinterpret_borrow<py::object>(python->owner);
  using Mutable = std::remove_const_t<T>;
  py::object reference =
      py::cast(const_cast<Mutable*>(shared.get()), py::return_value_policy::reference);
  py::capsule keeper(new std::shared_ptr<T>(shared),
                     [](void* p) { delete static_cast<std::shared_ptr<T>*>(p); });
  py::detail::keep_alive_impl(reference, keeper);
  return reference;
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
