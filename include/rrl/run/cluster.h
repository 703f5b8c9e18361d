#pragma once
/// \file
/// The processes of one study (docs/CLUSTER.md): this process alone, or the ranks of an MPI job
/// when rrl was built with MPI and the program was started by an MPI launcher (mpirun, srun).
/// Rank 0 is the root: it coordinates the batches (run/batch.h), writes every file and prints
/// every line; the other ranks only compute, their stdout and stderr going to /dev/null unless
/// RRL_RANK_LOGS=1 is set.

#include <string>

namespace rrl::run {

struct Cluster {
  int rank = 0;  ///< this process's rank (0 without MPI)
  int size = 1;  ///< the number of processes of the study
};

/// The study's processes. The first call initialises MPI when the environment says an MPI
/// launcher started this process (OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK set); throws
/// std::invalid_argument when it did so with more than one process but rrl was built without
/// MPI (each would run the whole study), or MPI cannot give the thread support batches need.
const Cluster& cluster();

/// Whether this process writes the outputs (rank 0, or the only process).
inline bool is_root() { return cluster().rank == 0; }

/// Sends this process's stdout and stderr to /dev/null (unless RRL_RANK_LOGS=1) when the
/// launcher's environment says it is not rank 0 (OMPI_COMM_WORLD_RANK, PMIX_RANK, PMI_RANK), so
/// that what every rank would print alike, a parse error included, is printed once. Called by
/// cli::run before it parses the command line; MPI is not started.
void mute_other_ranks();

/// For a program that does not cut its work into units (linear_hinf, evaluate): throws
/// std::invalid_argument naming `program` when a launcher started it as several processes,
/// each of which would run the whole program on the same outputs. MPI is not started, so every
/// rank refuses alike and at once (docs/RELIABILITY.md#mpi).
void refuse_several_processes(const std::string& program);

/// Ends this process's part of the study with exit code `code`, returned: with MPI, finalises
/// it when every rank ends alike (code 0 or the agreed 130 of a stopped study); after an error
/// on one rank it returns without finalising, since the other ranks may be waiting for it and
/// the launcher ends them all when one exits with a non-zero code. A rank other than 0 that
/// ends with an error waits 3 s first, so that rank 0, failing alike, is the first to exit and
/// its error line is printed before the launcher ends the job (docs/RELIABILITY.md#mpi).
int finish(int code);

}  // namespace rrl::run
