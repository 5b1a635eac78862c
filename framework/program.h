#pragma once
// Program: a system flattened at Build() into leaves, buffer offsets and an evaluation order.
// Everything the hot path needs is resolved here to integers: no strings, no lookups, no
// allocation while evaluating.
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "framework/types.h"

namespace blocksim {

class Context;
class LeafContext;
class LeafSystem;
class System;

/// [begin, begin + size) in one of the context's contiguous buffers.
struct Segment {
  int begin = 0;
  int size = 0;
};

struct LeafSlot {
  const LeafSystem* leaf = nullptr;
  int index = 0;                   // this slot's position in Program::slots
  Segment xc;                      // in Context continuous state
  Segment xd;                      // in Context discrete state
  std::vector<Segment> inputs;     // in Context signals: where each input reads from
  std::vector<Segment> outputs;    // in Context signals: where each output is written
  std::vector<Segment> caches;     // in Context cache values: each cache entry of the leaf
  int first_cache = 0;             // the index of its first cache entry in Context
  std::uint64_t stream = 0;        // StreamId of the leaf's path: its random stream within a seed
};

/// One output computation resolved at Build(): what the evaluation loops call, in order.
struct OutputCall {
  const LeafSystem* leaf = nullptr;
  const LeafSlot* slot = nullptr;
  void (LeafSystem::*method)(const LeafContext&, VectorRef) const = nullptr;  // or else
  const std::function<void(const LeafContext&, VectorRef)>* function = nullptr;
  Segment out;  // in Context signals
};

struct ScheduledEvent {
  int slot = 0;
  int event = 0;  // index into the leaf's periodic_events()
  double period_s = 0;
  double offset_s = 0;
};

struct Program {
  // The call lists point into `slots`: a copy would point into the original.
  Program() = default;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  std::vector<LeafSlot> slots;
  std::vector<std::pair<int, int>> output_order;  // (slot, output port), topologically sorted
  // The part of output_order that the derivatives need: outputs read, directly or through
  // direct feedthrough, by leaves with continuous state. A sampled controller behind a ZOH is
  // not evaluated between samples.
  std::vector<std::pair<int, int>> derivative_order;
  // The outputs the derivatives need that are constant between events (sampled outputs, and
  // what only they feed): computed after each event's updates, not at every stage.
  std::vector<std::pair<int, int>> refresh_order;
  // The outputs read by leaves with periodic events or initialization updates, directly or
  // through direct feedthrough: what an event time computes before its updates.
  std::vector<std::pair<int, int>> event_order;
  std::vector<int> continuous_slots;              // slots with continuous state
  std::vector<Segment> inputs;                    // the compiled system's own input ports
  std::vector<Segment> outputs;                   // the compiled system's own output ports
  int num_signals = 0;
  int num_cache_values = 0;
  int num_cache_entries = 0;
  int num_continuous = 0;
  int num_discrete = 0;
  std::vector<ScheduledEvent> events;
  std::vector<int> initialization_slots;
  std::unordered_map<const System*, int> slot_of;

  /// Computes every leaf output, in dependency order, into the context's signal buffer.
  void CalcOutputs(Context& context) const;
  /// Computes the outputs of event_order: before publishes and discrete updates.
  void CalcEventOutputs(Context& context) const;
  /// Computes the outputs of refresh_order: after any change of discrete state or fixed inputs.
  void RefreshSampledOutputs(Context& context) const;
  /// The varying outputs the derivatives need, then ẋ of every leaf into `xdot`
  /// (num_continuous doubles). Sampled outputs are used as last refreshed; others are left.
  void CalcDerivatives(Context& context, double* xdot) const;
  /// Lays out the cache entries of every slot and resolves the orders into calls (both
  /// compilers call it last).
  void Finalize();
  /// The slot of a leaf of this program; throws naming the system otherwise.
  int SlotOf(const System& leaf) const;
  /// The slot whose continuous state holds global index `i`.
  int SlotOfContinuousIndex(int i) const;

 private:
  std::vector<OutputCall> Resolve(const std::vector<std::pair<int, int>>& order) const;
  static void CalcOutputsIn(const std::vector<OutputCall>& calls, Context& context);

  std::vector<OutputCall> output_calls_, event_calls_, refresh_calls_, derivative_calls_;
};

}  // namespace blocksim
