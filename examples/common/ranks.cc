#include "examples/common/ranks.h"

#include <cstdlib>

#ifdef BLOCKSIM_HAVE_MPI
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#endif

namespace blocksim {

#ifdef BLOCKSIM_HAVE_MPI

namespace {

constexpr int kTagRequest =
    1;                       // rank → 0: the last item and its result (nothing at first); "more?"
constexpr int kTagItem = 2;  // 0 → rank: an item, or −1: the job is done
constexpr int kTagJob = 3;   // 0 → rank: a job
constexpr int kTagRelease = 4;  // 0 → rank: no more jobs

std::string Receive(int source, int tag, int* from = nullptr) {
  MPI_Status status;
  MPI_Probe(source, tag, MPI_COMM_WORLD, &status);
  int bytes = 0;
  MPI_Get_count(&status, MPI_BYTE, &bytes);
  std::string message(static_cast<std::size_t>(bytes), '\0');
  MPI_Recv(message.data(), bytes, MPI_BYTE, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  if (from) *from = status.MPI_SOURCE;
  return message;
}

void Send(const std::string& message, int destination, int tag) {
  MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, destination, tag,
           MPI_COMM_WORLD);
}

}  // namespace

int RunOnRanks(int argc, char** argv, const std::function<int(int, char**, const Ranks&)>& body) {
  Ranks ranks;
  ranks.mpi =
      std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
  if (ranks.mpi) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &ranks.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks.size);
  }
  const int status = body(argc, argv, ranks);
  if (ranks.mpi) MPI_Finalize();
  return status;
}

int ShareStatus(const Ranks& ranks, int status) {
  int largest = status;
  if (ranks.mpi) MPI_Allreduce(&status, &largest, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return largest;
}

int AbortRanks(const Ranks& ranks, int status) {
  if (ranks.mpi) MPI_Abort(MPI_COMM_WORLD, status);
  return status;
}

void RunJobOnRanks(const std::string& job, const std::vector<std::int64_t>& items, int threads,
                   const ItemFunction& compute, const ItemSink& sink) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size == 1) threads = std::max(threads, 1);  // someone must compute
  for (int r = 1; r < size; ++r) Send(job, r, kTagJob);

  // One queue for rank 0's threads and the other ranks; results reach `sink` on this thread.
  std::mutex mutex;
  std::size_t next = 0;
  bool stopped = false;
  auto take = [&](std::int64_t* item) {
    std::lock_guard<std::mutex> lock(mutex);
    if (stopped || next == items.size()) return false;
    *item = items[next++];
    return true;
  };
  std::deque<std::pair<std::int64_t, std::string>> local_results;
  std::exception_ptr local_error;
  std::atomic<int> local_running{threads};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&] {
      std::int64_t item = 0;
      try {
        while (take(&item)) {
          std::string result = compute(item);
          std::lock_guard<std::mutex> lock(mutex);
          local_results.emplace_back(item, std::move(result));
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!local_error) local_error = std::current_exception();
        stopped = true;
      }
      --local_running;
    });
  }
  auto stop_and_join = [&] {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopped = true;
    }
    for (auto& t : pool)
      if (t.joinable()) t.join();  // a sink may fail after they were joined
  };
  auto drain_local = [&] {
    std::deque<std::pair<std::int64_t, std::string>> ready;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready.swap(local_results);
    }
    for (const auto& [item, result] : ready) sink(item, result);
  };
  try {
    int remote_running = size - 1;
    while (remote_running > 0 || local_running > 0) {
      int flag = 0;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
      if (flag) {
        int from = 0;
        const std::string message = Receive(MPI_ANY_SOURCE, kTagRequest, &from);
        if (!message.empty()) {
          ByteReader reader(message);
          const auto item = reader.Get<std::int64_t>();
          sink(item, message.substr(sizeof item));
        }
        std::int64_t item = -1;
        if (!take(&item)) {
          item = -1;
          --remote_running;
        }
        MPI_Send(&item, 1, MPI_INT64_T, from, kTagItem, MPI_COMM_WORLD);
        continue;
      }
      drain_local();
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    for (auto& t : pool) t.join();
    drain_local();
  } catch (...) {
    stop_and_join();
    throw;
  }
  if (local_error) std::rethrow_exception(local_error);
}

void ReleaseRanks() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  for (int r = 1; r < size; ++r) Send("", r, kTagRelease);
}

void ServeRankZero(const std::function<ItemFunction(const std::string& job)>& start_job) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  while (true) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagRelease) {
      Receive(0, kTagRelease);
      return;
    }
    const std::string job = Receive(0, kTagJob);
    std::int64_t item = -1;
    try {
      const ItemFunction compute = start_job(job);
      std::string message;  // the last item's result, sent with the next request
      while (true) {
        Send(message, 0, kTagRequest);
        MPI_Recv(&item, 1, MPI_INT64_T, 0, kTagItem, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (item < 0) break;
        ByteWriter writer;
        writer.Put(item);
        message = writer.bytes() + compute(item);
      }
    } catch (const std::exception& e) {  // rank 0 would wait for this item for ever
      std::fprintf(stderr, "error: rank %d, item %lld: %s\n", rank, static_cast<long long>(item),
                   e.what());
      MPI_Abort(MPI_COMM_WORLD, 1);
    }
  }
}

#else  // without MPI: one rank, and no work ever handed to others

int RunOnRanks(int argc, char** argv, const std::function<int(int, char**, const Ranks&)>& body) {
  return body(argc, argv, Ranks{});
}

int ShareStatus(const Ranks&, int status) { return status; }

int AbortRanks(const Ranks&, int status) { return status; }

namespace {
[[noreturn]] void NoMpi() { throw std::logic_error("blocksim was built without MPI"); }
}  // namespace

void RunJobOnRanks(const std::string&, const std::vector<std::int64_t>&, int, const ItemFunction&,
                   const ItemSink&) {
  NoMpi();
}

void ReleaseRanks() { NoMpi(); }

void ServeRankZero(const std::function<ItemFunction(const std::string&)>&) { NoMpi(); }

#endif

}  // namespace blocksim
