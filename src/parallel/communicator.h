#pragma once
// The ranks of an MPI run (doc/parallel.md section 2): who this is, reductions that give every
// rank the same bits as the serial run's (min, max, exact sums), and the exchange of byte
// messages between every pair of ranks that halos and migrating particles travel in. Built
// only with MPI (SPHFOAM_MPI).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/exactSum.h"

namespace sph::parallel {

class Communicator {
 public:
  // Starts MPI (threads: only the main one calls MPI, OpenMP's work between the calls); mpirun
  // passes nothing on the command line.
  // InputError if the MPI library cannot give that.
  Communicator();
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  int rank() const { return rank_; }
  // Ends every rank's process (MPI_Abort): for an error found by one rank alone.
  [[noreturn]] void abort(int code) const;
  int size() const { return size_; }

  double min(double x) const;
  double max(double x) const;
  std::int64_t min(std::int64_t x) const;
  std::int64_t sum(std::int64_t x) const;
  // The exact sum of every rank's partial sum, rounded once: the same bits on every rank, and
  // those of one ExactSum over all the terms in any order (the serial run's).
  double sum(const ExactSum& partial) const;

  // Sends to[r] to rank r (to itself too) and returns what each rank sent to this one, in
  // rank order. Every rank must call it, with size() messages (empty ones allowed).
  std::vector<std::vector<std::byte>> exchange(const std::vector<std::vector<std::byte>>& to) const;
  // The same where this rank knows what it receives (fromSizes[r] bytes from rank r: a halo
  // refresh, sized at the last repartition): no collective, and only non-empty messages travel,
  // so a rank exchanges with its neighbours alone. Every rank must call it, with sizes that
  // match what the others send.
  std::vector<std::vector<std::byte>> exchangeKnown(const std::vector<std::vector<std::byte>>& to,
                                                    const std::vector<std::size_t>& fromSizes) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace sph::parallel
