#pragma once
#include <vector>

#include "framework/leaf_system.h"

namespace blocksim {

/// Multiplexer   y = [u0; u1; ...]
///   inputs:  u0 [sizes[0]], u1 [sizes[1]], ...
///   outputs: y [Σ sizes]   (direct feedthrough)
class Multiplexer final : public LeafSystem {
 public:
  explicit Multiplexer(std::vector<int> sizes, std::string name = "mux")
      : LeafSystem(std::move(name)) {
    if (sizes.empty()) ThrowInvalid("needs at least one input");
    int total = 0;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      DeclareInputPort("u" + std::to_string(i), sizes[i]);
      total += sizes[i];
    }
    DeclareOutputPort("y", total, &Multiplexer::CalcY, DirectFeedthrough::All(),
                      ReadsTimeOrState::kNo);
  }

 private:
  void CalcY(const LeafContext& c, VectorRef y) const {
    // Plain loops: a dynamic-size segment or std::copy_n (a memmove call) costs more than
    // copying the 2 values of a joint vector.
    double* out = y.data();
    for (int i = 0; i < num_input_ports(); ++i) {
      const auto u = c.input(i);
      const double* in = u.data();
      ForEachIndex(u.size(), [&](Eigen::Index k) { out[k] = in[k]; });
      out += u.size();
    }
  }
};

/// Demultiplexer   [y0; y1; ...] = u
///   inputs:  u [Σ sizes]
///   outputs: y0 [sizes[0]], y1 [sizes[1]], ...   (direct feedthrough)
class Demultiplexer final : public LeafSystem {
 public:
  explicit Demultiplexer(std::vector<int> sizes, std::string name = "demux")
      : LeafSystem(std::move(name)) {
    if (sizes.empty()) ThrowInvalid("needs at least one output");
    int total = 0;
    for (int s : sizes) {
      if (s <= 0) ThrowInvalid("output size " + std::to_string(s) + ", must be > 0");
      starts_.push_back(total);
      total += s;
    }
    u_ = DeclareInputPort("u", total).index();
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      DeclareOutputPort(
          "y" + std::to_string(i), sizes[i],
          [this, i](const LeafContext& c, VectorRef y) {
            y = c.input(u_).segment(starts_[i], y.size());
          },
          DirectFeedthrough::All(), ReadsTimeOrState::kNo);
    }
  }

 private:
  std::vector<int> starts_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
