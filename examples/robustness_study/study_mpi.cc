// The MPI side of robustness_study (built only where MPI is found). Only the main thread of each
// rank calls MPI (MPI_THREAD_FUNNELED); rank 0's own worker threads share its queue of items.
#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "examples/robustness_study/study_runner.h"

namespace blocksim {

namespace {

constexpr int kTagRequest = 1;  // worker → 0: a result (or nothing, the first time); "more?"
constexpr int kTagItem = 2;     // 0 → worker: an item, or cell −1 for "done"

// A result as bytes: cell, index, seed, wall, the values, the note, the error.
std::vector<char> Pack(int cell, const MonteCarloResult& r) {
  std::vector<char> out;
  auto put = [&](const void* p, std::size_t n) {
    const std::size_t at = out.size();
    out.resize(at + n);
    if (n > 0) std::memcpy(out.data() + at, p, n);
  };
  auto put_string = [&](const std::string& s) {
    const std::uint64_t n = s.size();
    put(&n, sizeof n);
    put(s.data(), s.size());
  };
  const std::uint64_t values = r.output.values.size();
  put(&cell, sizeof cell);
  put(&r.index, sizeof r.index);
  put(&r.seed, sizeof r.seed);
  put(&r.wall_s, sizeof r.wall_s);
  put(&values, sizeof values);
  put(r.output.values.data(), values * sizeof(double));
  put_string(r.output.note);
  put_string(r.error);
  return out;
}

std::pair<int, MonteCarloResult> Unpack(const std::vector<char>& in) {
  std::size_t at = 0;
  auto get = [&](void* p, std::size_t n) {
    if (at + n > in.size()) throw std::runtime_error("MPI: a truncated result message");
    std::memcpy(p, in.data() + at, n);
    at += n;
  };
  auto get_string = [&] {
    std::uint64_t n = 0;
    get(&n, sizeof n);
    std::string s(n, '\0');
    get(s.data(), n);
    return s;
  };
  int cell = 0;
  MonteCarloResult r;
  std::uint64_t values = 0;
  get(&cell, sizeof cell);
  get(&r.index, sizeof r.index);
  get(&r.seed, sizeof r.seed);
  get(&r.wall_s, sizeof r.wall_s);
  get(&values, sizeof values);
  r.output.values.resize(values);
  get(r.output.values.data(), values * sizeof(double));
  r.output.note = get_string();
  r.error = get_string();
  return {cell, std::move(r)};
}

MonteCarloResult Run(const Study& study, const std::vector<StudyCell>& cells, const StudyItem& item) {
  return RunSample(CellFunction(study, cells[item.cell]), item.sample_index,
                   SampleSeed(study.seed, item.sample_index));
}

// A rank other than 0: ask for an item, compute it, send the result with the next request,
// until rank 0 answers with none.
void WorkForRankZero(const Study& study, const std::vector<StudyCell>& cells) {
  std::vector<char> message;
  while (true) {
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kTagRequest,
             MPI_COMM_WORLD);
    StudyItem item;
    std::int64_t wire[2];
    MPI_Recv(wire, 2, MPI_INT64_T, 0, kTagItem, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (wire[0] < 0) return;
    item.cell = static_cast<int>(wire[0]);
    item.sample_index = wire[1];
    message = Pack(item.cell, Run(study, cells, item));
  }
}

}  // namespace

void RunStudyOnMpi(const Study& study, const std::vector<StudyItem>& items, int threads,
                   const StudyResultSink& sink) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::vector<StudyCell> cells = study.Cells();

  if (rank != 0) return WorkForRankZero(study, cells);

  // Rank 0: one queue for its threads and the other ranks; results go to `sink` here only.
  std::mutex mutex;
  std::size_t next = 0;
  auto take = [&](StudyItem* item) {
    std::lock_guard<std::mutex> lock(mutex);
    if (next == items.size()) return false;
    *item = items[next++];
    return true;
  };
  std::deque<std::pair<int, MonteCarloResult>> local_results;
  std::atomic<int> local_running{threads};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&] {
      StudyItem item;
      while (take(&item)) {
        MonteCarloResult r = Run(study, cells, item);
        std::lock_guard<std::mutex> lock(mutex);
        local_results.emplace_back(item.cell, std::move(r));
      }
      --local_running;
    });
  }
  int remote_running = size - 1;
  auto drain_local = [&] {
    std::deque<std::pair<int, MonteCarloResult>> ready;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready.swap(local_results);
    }
    for (const auto& [cell, r] : ready) sink(cell, r);
  };
  while (remote_running > 0 || local_running > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      int bytes = 0;
      MPI_Get_count(&status, MPI_BYTE, &bytes);
      std::vector<char> message(bytes);
      MPI_Recv(message.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      if (bytes > 0) {
        const auto [cell, r] = Unpack(message);
        sink(cell, r);
      }
      StudyItem item;
      std::int64_t wire[2] = {-1, -1};
      if (take(&item)) {
        wire[0] = item.cell;
        wire[1] = item.sample_index;
      } else {
        --remote_running;
      }
      MPI_Send(wire, 2, MPI_INT64_T, status.MPI_SOURCE, kTagItem, MPI_COMM_WORLD);
      continue;
    }
    drain_local();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  for (auto& t : pool) t.join();
  drain_local();
}

}  // namespace blocksim
