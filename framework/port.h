#pragma once
// Input and output ports: named, fixed-size vector signals of a System. Two types, so that a
// connection cannot be made the wrong way round; one implementation.
#include <string>
#include <vector>

namespace blocksim {

class System;

class Port {
 public:
  const System& system() const { return *system_; }
  int index() const { return index_; }
  const std::string& name() const { return name_; }
  int size() const { return size_; }
  /// "system_path.port" for messages.
  std::string FullName() const;

 protected:
  Port(const System* system, int index, std::string name, int size)
      : system_(system), index_(index), name_(std::move(name)), size_(size) {}

 private:
  const System* system_;
  int index_;
  std::string name_;
  int size_;
};

class InputPort final : public Port {
 public:
  InputPort(const System* system, int index, std::string name, int size)
      : Port(system, index, std::move(name), size) {}
};

class OutputPort final : public Port {
 public:
  OutputPort(const System* system, int index, std::string name, int size)
      : Port(system, index, std::move(name), size) {}
};

}  // namespace blocksim
