// A batch over the ranks of an MPI job (rrl/run/batch.h, docs/CLUSTER.md). The root (rank 0)
// computes on its threads like every rank, and its main thread coordinates: it hands out the
// next unit to each request, receives the results, keeps them in the journal and, at the end,
// sends every rank the agreed end of the batch (and the results when they are wanted
// everywhere). A rank's threads take turns at MPI (MPI_THREAD_SERIALIZED). Every wait polls and
// sleeps rather than spinning in MPI, so that a rank with nothing to do leaves its core to those
// computing (two ranks share this machine's two cores).

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "batch_state.h"
#include "rrl/run/cluster.h"

namespace rrl::run::internal {

namespace {

enum Tag : int { kRequest = 1, kAssign = 2, kResult = 3, kDone = 4, kEnd = 5, kCancel = 6 };

// Bytes written and read in order.
struct Writer {
  std::string bytes;
  void i32(std::int32_t v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); }
  void text(const std::string& s) {
    i32(static_cast<std::int32_t>(s.size()));
    bytes += s;
  }
};
struct Reader {
  const std::string& bytes;
  size_t at = 0;
  std::int32_t i32() {
    std::int32_t v;
    if (at + sizeof v > bytes.size()) throw std::runtime_error("a truncated MPI message");
    std::memcpy(&v, bytes.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string text() {
    const auto n = static_cast<size_t>(i32());
    if (at + n > bytes.size()) throw std::runtime_error("a truncated MPI message");
    std::string s = bytes.substr(at, n);
    at += n;
    return s;
  }
};

// Waits for a message matching (source, tag) by polling, sleeping between polls (calling
// `between()` there); its status.
MPI_Status wait_for(int source, int tag, double* waited = nullptr,
                    const std::function<void()>& between = {}) {
  const auto start = std::chrono::steady_clock::now();
  auto pause = std::chrono::microseconds(50);
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      if (waited)
        *waited += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return status;
    }
    if (between) between();
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(2000));
  }
}

std::string receive(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string bytes(static_cast<size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

void send(const std::string& bytes, int dest, int tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string encode(int index, const Outcome& o) {
  Writer w;
  w.i32(index);
  w.i32(static_cast<std::int32_t>(o.ending));
  w.text(o.text);
  return w.bytes;
}

// The end of the batch every rank gets: the first failure (empty id: none), the agreed stop and
// decision, the results when wanted everywhere.
struct End {
  std::string failed_id;
  Outcome failure;
  BatchResult result;
};

std::string encode_end(const End& e, bool with_results) {
  Writer w;
  w.text(e.failed_id);
  w.i32(static_cast<std::int32_t>(e.failure.ending));
  w.text(e.failure.text);
  w.i32(e.result.stopped);
  w.i32(e.result.decided);
  w.i32(e.result.partial);
  w.i32(with_results ? static_cast<std::int32_t>(e.result.results.size()) : -1);
  if (with_results)
    for (const Result& r : e.result.results) {
      w.i32(r.has_value());
      w.text(r.value_or(""));
    }
  return w.bytes;
}

End decode_end(const std::string& bytes) {
  Reader r{bytes};
  End e;
  e.failed_id = r.text();
  e.failure.ending = static_cast<Ending>(r.i32());
  e.failure.text = r.text();
  e.result.stopped = r.i32();
  e.result.decided = r.i32();
  e.result.partial = r.i32();
  const int n = r.i32();
  for (int i = 0; i < n; ++i) {
    const bool has = r.i32();
    std::string text = r.text();
    e.result.results.push_back(has ? Result(std::move(text)) : std::nullopt);
  }
  return e;
}

// The root's side: its threads compute, its main thread coordinates until every other rank is
// done; then the end goes to every rank.
End coordinate(const Batch& batch, const BatchOptions& options, int size) {
  RootState state(batch, options);
  auto computed = std::chrono::steady_clock::now();  // when the root's threads ran out of units
  std::thread computing([&] {
    compute_threads(
        batch, std::max(1, options.threads), state.cancel(), [&] { return state.take(); },
        [&](int i, Outcome o) { state.deliver(i, std::move(o), 0); });
    computed = std::chrono::steady_clock::now();
  });
  bool cancel_sent = false;  // the decision (or a failure) told to the other ranks
  auto tell_cancel = [&] {
    if (cancel_sent || !state.cancel().load()) return;
    for (int rank = 1; rank < size; ++rank) send("", rank, kCancel);
    cancel_sent = true;
  };
  for (int done = 0; done < size - 1;) {
    const MPI_Status status =
        wait_for(MPI_ANY_SOURCE, MPI_ANY_TAG, &state.stats.wait_seconds, tell_cancel);
    const auto start = std::chrono::steady_clock::now();
    const std::string bytes = receive(status);
    if (status.MPI_TAG == kRequest) {
      Writer w;
      w.i32(state.take());
      send(w.bytes, status.MPI_SOURCE, kAssign);
    } else if (status.MPI_TAG == kResult) {
      Reader r{bytes};
      const int index = r.i32();
      const auto ending = static_cast<Ending>(r.i32());
      state.deliver(index, Outcome{ending, r.text()}, status.MPI_SOURCE);
      tell_cancel();
    } else if (status.MPI_TAG == kDone) {
      ++done;
    }
    state.stats.handle_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  computing.join();
  state.stats.idle_seconds = std::max(
      0.0, std::chrono::duration<double>(std::chrono::steady_clock::now() - computed).count());
  End e;
  if (const int f = state.first_failure(); f >= 0) {
    e.failed_id = batch.ids[f];
    e.failure = state.failure(f);
  }
  e.result = state.result();  // its stop: a unit missing, or the root's flag
  const std::string end = encode_end(e, options.everywhere);
  for (int rank = 1; rank < size; ++rank) send(end, rank, kEnd);
  return e;
}

// Another rank's side: its threads ask the root for units, compute them and send the results
// back, one thread at MPI at a time, while a listener turns the root's cancel (the batch is
// decided) into the units' cancel flag; then the end of the batch from the root.
End serve(const Batch& batch, const BatchOptions& options) {
  std::mutex mpi;
  std::atomic<bool> cancel{false}, computing{true};
  auto take = [&] {
    std::lock_guard<std::mutex> lock(mpi);
    send("", 0, kRequest);
    const std::string bytes = receive(wait_for(0, kAssign));
    Reader r{bytes};
    return static_cast<int>(r.i32());
  };
  auto deliver = [&](int index, Outcome o) {
    const std::string bytes = encode(index, o);
    std::lock_guard<std::mutex> lock(mpi);
    send(bytes, 0, kResult);
  };
  auto cancel_arrived = [&] {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(0, kCancel, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      receive(status);
      cancel = true;
    }
    return flag != 0;
  };
  std::thread listener([&] {
    while (computing.load() && !cancel.load()) {
      {
        std::lock_guard<std::mutex> lock(mpi);
        cancel_arrived();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  compute_threads(batch, std::max(1, options.threads), cancel, take, deliver);
  computing = false;
  listener.join();
  send("", 0, kDone);
  End e = decode_end(receive(wait_for(0, kEnd)));
  while (cancel_arrived()) {
  }  // a cancel sent before the end, not yet read: it belongs to this batch
  return e;
}

}  // namespace

BatchResult run_batch_over_ranks(const Batch& batch, const BatchOptions& options) {
  const Cluster& c = cluster();
  End e = c.rank == 0 ? coordinate(batch, options, c.size) : serve(batch, options);
  if (!e.failed_id.empty()) rethrow(e.failed_id, e.failure);
  if (options.stop) options.stop->store(e.result.stopped);
  if (c.rank == 0) print_stats(e.result, c.size, std::max(1, options.threads));
  return e.result;
}

}  // namespace rrl::run::internal
