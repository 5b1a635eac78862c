#pragma once
#include <cassert>
#include <sstream>
#include <string>
#include <vector>

#include "framework/context.h"
#include "framework/leaf_system.h"
#include "framework/log.h"
#include "framework/memory.h"

namespace blocksim {

/// LogSink   at t_k = k·period + offset records (t_k, u(t_k)) into the context's Log
///   inputs: u [column_names.size()]
/// Memory for the samples of each AdvanceTo is reserved ahead; read with GetLog(context).
class LogSink final : public LeafSystem {
 public:
  LogSink(std::vector<std::string> column_names, double period_s, std::string name = "log",
          double offset_s = 0.0)
      : LeafSystem(std::move(name)), column_names_(std::move(column_names)) {
    if (column_names_.empty()) ThrowInvalid("needs at least one column name");
    u_ = DeclareInputPort("u", static_cast<int>(column_names_.size())).index();
    DeclarePeriodicPublish(period_s, offset_s, &LogSink::Record);
  }

  const Log& GetLog(const Context& context) const { return AsLog(*context.records(*this)); }
  /// Moves the log out of the context (leaving it empty), instead of copying a long one.
  Log TakeLog(Context& context) const {
    Log& log = AsLog(*context.upd_records(*this));
    Log taken = std::move(log);
    log.column_names = column_names_;
    return taken;
  }

 private:
  // This leaf's records are always a Log (DoAllocateRecords); checked in debug builds.
  static Log& AsLog(LeafRecords& records) {
    assert(dynamic_cast<Log*>(&records) != nullptr && "LogSink records of another type");
    return static_cast<Log&>(records);
  }
  static const Log& AsLog(const LeafRecords& records) {
    return AsLog(const_cast<LeafRecords&>(records));
  }
  std::unique_ptr<LeafRecords> DoAllocateRecords() const override {
    auto log = std::make_unique<Log>();
    log->column_names = column_names_;
    return log;
  }
  void DoReserveRecords(LeafRecords& records, std::size_t samples) const override {
    const double bytes = static_cast<double>(samples) * 8.0 * (1.0 + column_names_.size());
    if (bytes > MemoryBudgetBytes()) {
      std::ostringstream why;
      why.precision(3);
      why << "this run would log " << static_cast<double>(samples) << " samples of "
          << column_names_.size() << " values (" << bytes / (1 << 30)
          << " GiB), more than a quarter of this machine's memory: a shorter run, a longer log "
             "period, or no log";
      ThrowInvalid(why.str());
    }
    auto& log = AsLog(records);
    log.times.reserve(log.times.size() + samples);
    log.values.reserve(log.values.size() + samples * column_names_.size());
  }
  void Record(const LeafContext& c, LeafRecords& records) const {
    auto& log = AsLog(records);
    log.times.push_back(c.time());
    const auto u = c.input(u_);
    log.values.insert(log.values.end(), u.data(), u.data() + u.size());
  }

  std::vector<std::string> column_names_;
  int u_ = 0;  // input port
};

}  // namespace blocksim
