#pragma once
// A program's work on MPI ranks (robustness_study, tune_gains): started by `mpirun -n K` and
// built with MPI (BLOCKSIM_WITH_MPI), rank 0 owns the outputs and announces jobs — a study's
// samples, a candidate's runs — whose items any rank computes; without mpirun (or without MPI)
// the program is one rank and the work functions here are never called. Only the main thread of
// a rank calls MPI (MPI_THREAD_FUNNELED); rank 0's own threads compute beside the other ranks.
// Jobs and results travel as bytes (ByteWriter / ByteReader).
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace blocksim {

struct Ranks {
  bool mpi = false;  // started by mpirun and built with MPI
  int rank = 0, size = 1;
  bool owner() const { return rank == 0; }
  /// What starts an error message of this rank: "" on rank 0 (the one that speaks for all),
  /// "rank N: " on another, whose failure alone would otherwise go unexplained.
  std::string ErrorPrefix() const { return owner() ? "" : "rank " + std::to_string(rank) + ": "; }
};

/// `body` as main's: under mpirun (when built with MPI) between MPI's start and end.
int RunOnRanks(int argc, char** argv, const std::function<int(int, char**, const Ranks&)>& body);

/// The largest of every rank's `status`, on every rank: all stop when one cannot start (its
/// tuning file unreadable on its host, rank 0's database in use). Every rank must call it.
int ShareStatus(const Ranks& ranks, int status);

/// Ends every rank at once (MPI_Abort) after a failure on rank 0 while the others may be at
/// work; without MPI returns `status`.
int AbortRanks(const Ranks& ranks, int status);

/// An item's result as bytes; may be called on several threads at once.
using ItemFunction = std::function<std::string(std::int64_t item)>;
using ItemSink = std::function<void(std::int64_t item, const std::string& result)>;

/// Rank 0: sends `job` to the other ranks, then hands out `items` one at a time to whichever
/// asks (a rank that finishes early takes more) while `threads` threads of its own compute them
/// with `compute`; `sink` gets every result on this thread, one at a time. Returns when all are
/// in. An exception of `sink` stops the handing out (the job is then unfinished on the other
/// ranks: end them with AbortRanks).
void RunJobOnRanks(const std::string& job, const std::vector<std::int64_t>& items, int threads,
                   const ItemFunction& compute, const ItemSink& sink);

/// Rank 0, when there is no more work: lets the other ranks' ServeRankZero return.
void ReleaseRanks();

/// Every other rank: for each job rank 0 sends, `start_job(job)` gives the function of its
/// items, computed as rank 0 hands them out; returns at ReleaseRanks.
void ServeRankZero(const std::function<ItemFunction(const std::string& job)>& start_job);

/// Numbers, strings and vectors of numbers as bytes, read back in the same order.
class ByteWriter {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    Append(&value, sizeof value);
  }
  void PutString(const std::string& s) {
    Put<std::uint64_t>(s.size());
    Append(s.data(), s.size());
  }
  template <typename T>
  void PutVector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    Put<std::uint64_t>(v.size());
    Append(v.data(), v.size() * sizeof(T));
  }
  const std::string& bytes() const { return bytes_; }

 private:
  void Append(const void* p, std::size_t n) { bytes_.append(static_cast<const char*>(p), n); }
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::string bytes) : bytes_(std::move(bytes)) {}
  template <typename T>
  T Get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    Copy(&value, sizeof value);
    return value;
  }
  std::string GetString() {
    std::string s(Count(1), '\0');
    Copy(s.data(), s.size());
    return s;
  }
  template <typename T>
  std::vector<T> GetVector() {
    std::vector<T> v(Count(sizeof(T)));
    Copy(v.data(), v.size() * sizeof(T));
    return v;
  }

 private:
  std::size_t Count(std::size_t item_size) {
    const auto n = Get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / item_size) Truncated();
    return static_cast<std::size_t>(n);
  }
  void Copy(void* p, std::size_t n) {
    if (n > bytes_.size() - at_) Truncated();
    if (n > 0) std::memcpy(p, bytes_.data() + at_, n);
    at_ += n;
  }
  [[noreturn]] static void Truncated() {
    throw std::runtime_error("a truncated message between MPI ranks");
  }
  std::string bytes_;  // its own copy: a message may be a temporary
  std::size_t at_ = 0;
};

}  // namespace blocksim
