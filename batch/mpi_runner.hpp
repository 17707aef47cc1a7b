#pragma once
// The batch across MPI ranks (OpenMPI): `mpirun -np N pkmfem batch CASE --out DIR`. MPI is
// used in this file pair only.
//
// Rank 0 owns the results store: it opens (and locks) it, lists the poses to evaluate, hands
// them out on request in chunks (guided self-scheduling: a chunk is a quarter of the
// remaining work per worker, 1..16 poses, so long poses balance), and evaluates poses itself
// on `jobs` local threads meanwhile. Ranks >= 1 compute the same pose list from the case (it
// is deterministic), evaluate what they are given, write each record into the store folder
// themselves (records/<key>.json, atomically, as rank 0 does) and send the chunk's table
// entries (key, status, CSV row) back with their next request; rank 0 adopts them (checking
// the key is one it handed out and the file is there) and writes results.csv at the end.
// Each worker keeps two requests in flight, so the next chunk is there when the current one
// is done. A rank that dies makes OpenMPI end the whole job; every record written is on disk
// (atomic writes), so the cost is the poses then in flight (at most two chunks per rank, <= 32
// poses), and a rerun of the same command finishes the study. Every rank limits OpenMP to
// one thread. Records and VTK files (DIR/vtk) are written by the rank that evaluates the pose:
// DIR must be on a file system every rank sees.
#include <optional>
#include <string>

#include "batch/batch_runner.hpp"

namespace pkm::batch {

/// True when this process was started by mpirun / an MPI launcher (OMPI_COMM_WORLD_SIZE,
/// PMIX_RANK or PMI_RANK in the environment). Single processes never initialise MPI.
[[nodiscard]] bool launched_by_mpi() noexcept;

/// The batch across all ranks. Returns the summary on rank 0 and nullopt on the others.
/// Errors of rank 0 before the work starts (foreign store, ...) are thrown on rank 0 and
/// make the other ranks return nullopt; errors during the work abort the job (MPI_Abort).
/// Test hook: PKMFEM_TEST_RANK_EXIT_AFTER=N makes every rank >= 1 exit (status 17) right
/// after sending the chunk that holds its N-th record, to test that a dead rank costs only
/// its unfinished poses.
[[nodiscard]] std::optional<BatchSummary> run_batch_mpi(const casefile::CaseFile& c, const std::string& dir,
                                                        const BatchOptions& o);

}  // namespace pkm::batch
