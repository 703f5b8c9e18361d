// The study's processes (rrl/run/cluster.h).

#include "rrl/run/cluster.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#ifdef RRL_WITH_MPI
#include <mpi.h>
#endif

namespace rrl::run {

namespace {

// The number of processes an MPI launcher said it started (0: none did).
int launched_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE", "SLURM_NTASKS"}) {
    if (std::string(name) == "SLURM_NTASKS" && !std::getenv("PMI_RANK") &&
        !std::getenv("PMIX_RANK"))
      continue;  // inside a Slurm allocation but not started by srun's MPI support
    if (const char* v = std::getenv(name)) return std::atoi(v);
  }
  if (std::getenv("PMIX_RANK") || std::getenv("PMI_RANK")) return 1;  // size unknown yet
  return 0;
}

// The other ranks print nothing (their lines would repeat the root's) unless RRL_RANK_LOGS=1.
void silence_other_ranks(int rank) {
  if (rank == 0) return;
  if (const char* logs = std::getenv("RRL_RANK_LOGS"); logs && std::string(logs) == "1") return;
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;
  ::dup2(null, STDOUT_FILENO);
  ::dup2(null, STDERR_FILENO);
  ::close(null);
}

// This process's rank once MPI started (-1: not started).
std::atomic<int> started_rank{-1};

// This process's rank as the launcher's environment says it (-1: not said).
int launched_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const char* v = std::getenv(name); v && *v) return std::atoi(v);
  return -1;
}

Cluster start() {
  Cluster c;
  const int size = launched_size();
  if (size == 0) return c;
#ifdef RRL_WITH_MPI
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  if (provided < MPI_THREAD_SERIALIZED)
    throw std::invalid_argument(
        "MPI gives no MPI_THREAD_SERIALIZED support: batches need it to compute on threads");
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size);
  started_rank = c.rank;
  silence_other_ranks(c.rank);
#else
  silence_other_ranks(std::max(0, launched_rank()));
  if (size > 1)
    throw std::invalid_argument("started as " + std::to_string(size) +
                                " MPI processes, but this rrl was built without MPI: each would "
                                "run the whole study (rebuild with MPI found: docs/CLUSTER.md)");
#endif
  return c;
}

}  // namespace

const Cluster& cluster() {
  static const Cluster c = start();
  return c;
}

void mute_other_ranks() {
  if (launched_size() > 1) silence_other_ranks(std::max(0, launched_rank()));
}

void refuse_several_processes(const std::string& program) {
  const int size = launched_size();
  if (size <= 1) return;
  throw std::invalid_argument(program +
                              " runs as one process, but an MPI launcher (mpirun, srun) started " +
                              std::to_string(size) +
                              " processes, each of which would run all of it on the same "
                              "outputs: run it without mpirun (docs/RELIABILITY.md#mpi)");
}

int finish(int code) {
#ifdef RRL_WITH_MPI
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  if (initialized && !finalized && (code == 0 || code == 130)) MPI_Finalize();
#endif
  // Another rank that fails lets rank 0 end first: every rank runs the same program, so rank 0
  // fails alike and prints the error, and mpirun, which ends the job when the first process
  // exits with an error, must not end rank 0 before that line is out. (A failure of this rank
  // alone still ends the job, 3 s later.)
  const int rank = started_rank >= 0 ? started_rank.load() : launched_rank();
  if (code != 0 && code != 130 && launched_size() > 1 && rank > 0)
    std::this_thread::sleep_for(std::chrono::seconds(3));
  return code;
}

}  // namespace rrl::run
