#include "parallel/communicator.h"

#include <mpi.h>

#include <cstdlib>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include "core/errors.h"

namespace sph::parallel {

Communicator::Communicator() {
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw InputError("the MPI library does not allow OpenMP threads beside it (MPI_THREAD_FUNNELED)");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Communicator::~Communicator() { MPI_Finalize(); }

void Communicator::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::abort();  // not reached
}

double Communicator::min(double x) const {
  double y = x;
  MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return y;
}

double Communicator::max(double x) const {
  double y = x;
  MPI_Allreduce(&x, &y, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return y;
}

std::int64_t Communicator::min(std::int64_t x) const {
  std::int64_t y = x;
  MPI_Allreduce(&x, &y, 1, MPI_INT64_T, MPI_MIN, MPI_COMM_WORLD);
  return y;
}

std::int64_t Communicator::sum(std::int64_t x) const {
  std::int64_t y = x;
  MPI_Allreduce(&x, &y, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  return y;
}

double Communicator::sum(const ExactSum& partial) const {
  // Every rank's terms to every rank, merged in rank order: exact, so the order is moot, and
  // each rank rounds the same exact sum.
  const std::vector<double> mine = partial.terms();
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(static_cast<std::size_t>(size_)), offsets(counts.size());
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  ExactSum total;
  for (double t : all) total.add(t);
  return total.value();
}

std::vector<std::vector<std::byte>> Communicator::exchange(
    const std::vector<std::vector<std::byte>>& to) const {
  const auto n = static_cast<std::size_t>(size_);
  if (to.size() != n)
    throw std::logic_error(fmt::format("exchange: {} messages for {} ranks", to.size(), n));
  std::vector<long long> sendCounts(n), receiveCounts(n);
  for (std::size_t r = 0; r < n; ++r) sendCounts[r] = static_cast<long long>(to[r].size());
  MPI_Alltoall(sendCounts.data(), 1, MPI_LONG_LONG, receiveCounts.data(), 1, MPI_LONG_LONG,
               MPI_COMM_WORLD);
  // Point to point: one message each way per pair (empty ones too, so that every receive is
  // matched); sizes known in advance.
  std::vector<std::vector<std::byte>> from(n);
  std::vector<MPI_Request> requests;
  requests.reserve(2 * n);
  for (std::size_t r = 0; r < n; ++r) {
    from[r].resize(static_cast<std::size_t>(receiveCounts[r]));
    if (receiveCounts[r] > std::numeric_limits<int>::max() ||
        sendCounts[r] > std::numeric_limits<int>::max())
      throw std::length_error("exchange: a message of more than 2 GiB");
    requests.emplace_back();
    MPI_Irecv(from[r].data(), static_cast<int>(receiveCounts[r]), MPI_BYTE, static_cast<int>(r), 0,
              MPI_COMM_WORLD, &requests.back());
  }
  for (std::size_t r = 0; r < n; ++r) {
    requests.emplace_back();
    MPI_Isend(to[r].data(), static_cast<int>(sendCounts[r]), MPI_BYTE, static_cast<int>(r), 0,
              MPI_COMM_WORLD, &requests.back());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  return from;
}

std::vector<std::vector<std::byte>> Communicator::exchangeKnown(
    const std::vector<std::vector<std::byte>>& to, const std::vector<std::size_t>& fromSizes) const {
  const auto n = static_cast<std::size_t>(size_);
  if (to.size() != n || fromSizes.size() != n)
    throw std::logic_error(fmt::format("exchangeKnown: {} messages and {} sizes for {} ranks",
                                       to.size(), fromSizes.size(), n));
  std::vector<std::vector<std::byte>> from(n);
  std::vector<MPI_Request> requests;
  requests.reserve(2 * n);
  for (std::size_t r = 0; r < n; ++r) {
    if (fromSizes[r] > static_cast<std::size_t>(std::numeric_limits<int>::max()) ||
        to[r].size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      throw std::length_error("exchangeKnown: a message of more than 2 GiB");
    from[r].resize(fromSizes[r]);
    if (fromSizes[r] == 0) continue;
    requests.emplace_back();
    MPI_Irecv(from[r].data(), static_cast<int>(fromSizes[r]), MPI_BYTE, static_cast<int>(r), 1,
              MPI_COMM_WORLD, &requests.back());
  }
  for (std::size_t r = 0; r < n; ++r) {
    if (to[r].empty()) continue;
    requests.emplace_back();
    MPI_Isend(to[r].data(), static_cast<int>(to[r].size()), MPI_BYTE, static_cast<int>(r), 1,
              MPI_COMM_WORLD, &requests.back());
  }
  MPI_Waitall(static_cast<int>(requests.size()), requests.data(), MPI_STATUSES_IGNORE);
  return from;
}

}  // namespace sph::parallel
