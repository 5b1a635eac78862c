#pragma once
// Input and output ports: named, fixed-size vector signals of a System.
#include <string>
#include <vector>

namespace blocksim {

class System;

class InputPort {
 public:
  InputPort(const System* system, int index, std::string name, int size)
      : system_(system), index_(index), name_(std::move(name)), size_(size) {}
  const System& system() const { return *system_; }
  int index() const { return index_; }
  const std::string& name() const { return name_; }
  int size() const { return size_; }
  /// "system_path.port" for messages.
  std::string FullName() const;

 private:
  const System* system_;
  int index_;
  std::string name_;
  int size_;
};

class OutputPort {
 public:
  OutputPort(const System* system, int index, std::string name, int size)
      : system_(system), index_(index), name_(std::move(name)), size_(size) {}
  const System& system() const { return *system_; }
  int index() const { return index_; }
  const std::string& name() const { return name_; }
  int size() const { return size_; }
  std::string FullName() const;

 private:
  const System* system_;
  int index_;
  std::string name_;
  int size_;
};

}  // namespace blocksim
