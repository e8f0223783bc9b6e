// The ranks' communicator and the halo and migration rules of doc/parallel.md section 2, run
// under mpirun with 1 to 4 ranks (tests/CMakeLists.txt: MpiRanks.*): reductions give every rank
// the serial run's bits; messages reach every rank, or only the neighbours of a halo refresh; each rank receives exactly the particles within the halo radius of
// its box, and after a move exactly those its box owns.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "parallel/communicator.h"
#include "parallel/subdomainBoxes.h"

namespace sph::parallel {
namespace {

Communicator* world = nullptr;

// Particles as the test sends them: id and position, packed as bytes.
struct Particle {
  std::int64_t id;
  io::Vec3 x;
};

std::vector<std::byte> pack(const std::vector<Particle>& particles) {
  std::vector<std::byte> bytes(particles.size() * sizeof(Particle));
  if (!bytes.empty()) std::memcpy(bytes.data(), particles.data(), bytes.size());
  return bytes;
}

std::vector<Particle> unpack(const std::vector<std::byte>& bytes) {
  std::vector<Particle> particles(bytes.size() / sizeof(Particle));
  if (!bytes.empty()) std::memcpy(particles.data(), bytes.data(), bytes.size());
  return particles;
}

// The same cloud on every rank: a 2D lattice of spacing dx over [0, 2] x [0, 1], jittered.
std::vector<Particle> cloud(double dx) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx);
  std::vector<Particle> particles;
  for (int i = 0; i * dx < 2.0; ++i)
    for (int k = 0; k * dx < 1.0; ++k)
      particles.push_back({static_cast<std::int64_t>(particles.size()),
                           {i * dx + jitter(random), 0.0, k * dx + jitter(random)}});
  return particles;
}

std::array<int, 3> layoutFor(int ranks) { return ranks == 4 ? std::array{2, 1, 2} : std::array{ranks, 1, 1}; }

SubdomainBoxes boxesOf(const std::vector<Particle>& particles, int ranks) {
  std::vector<io::Vec3> x;
  for (const Particle& p : particles) x.push_back(p.x);
  return SubdomainBoxes::simple(x, layoutFor(ranks), {-0.1, 0.0, -0.1}, {2.1, 0.0, 1.1});
}

std::vector<std::int64_t> ids(const std::vector<Particle>& particles) {
  std::vector<std::int64_t> result;
  for (const Particle& p : particles) result.push_back(p.id);
  std::sort(result.begin(), result.end());
  return result;
}

TEST(Communicator, ExactSumOverTheRanksIsTheSerialSumOnEveryRank) {
  // Terms of wildly different sizes and signs, dealt round the ranks.
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-40, 40);
  ExactSum serial, mine;
  for (int i = 0; i < 20000; ++i) {
    const double term = std::ldexp(mantissa(random), exponent(random));
    serial.add(term);
    if (i % world->size() == world->rank()) mine.add(term);
  }
  const double total = world->sum(mine);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(total), std::bit_cast<std::uint64_t>(serial.value()));
  EXPECT_EQ(world->max(total), world->min(total));  // the same bits on every rank
}

TEST(Communicator, MinMaxAndCountsCoverEveryRank) {
  EXPECT_EQ(world->min(10.0 + world->rank()), 10.0);
  EXPECT_EQ(world->max(10.0 + world->rank()), 10.0 + world->size() - 1);
  EXPECT_EQ(world->sum(std::int64_t{world->rank() + 1}), world->size() * (world->size() + 1) / 2);
}

TEST(Communicator, ExchangeDeliversEveryMessageFromEveryRank) {
  const auto n = static_cast<std::size_t>(world->size());
  std::vector<std::vector<std::byte>> to(n);
  for (std::size_t r = 0; r < n; ++r)  // to rank r: (rank r) bytes of value rank + 10 r
    to[r].assign(static_cast<std::size_t>(world->rank()) * 3 + r,
                 static_cast<std::byte>(world->rank() + 10 * r));
  const auto from = world->exchange(to);
  ASSERT_EQ(from.size(), n);
  for (std::size_t s = 0; s < n; ++s) {
    EXPECT_EQ(from[s].size(), s * 3 + static_cast<std::size_t>(world->rank())) << "from " << s;
    for (std::byte b : from[s]) EXPECT_EQ(b, static_cast<std::byte>(s + 10 * world->rank()));
  }
}

// Each rank keeps the particles its box owns, sends each other rank those within the radius of
// its box, and so holds exactly the particles of the other boxes within the radius of its own.
// A halo refresh's exchange: each rank sends only to the next ranks (a ring, one or two
// neighbours), sizes known on both sides; the messages arrive intact, the others stay empty,
// and an exchange() after it is not confused by it.
TEST(Communicator, ExchangeKnownDeliversTheMessagesBetweenNeighboursOnly) {
  const auto n = static_cast<std::size_t>(world->size());
  const auto self = static_cast<std::size_t>(world->rank());
  const std::size_t next = (self + 1) % n, previous = (self + n - 1) % n;
  std::vector<std::vector<std::byte>> to(n);
  to[next].assign(self + 5, static_cast<std::byte>(self));
  std::vector<std::size_t> sizes(n, 0);
  sizes[previous] = previous + 5;
  const auto from = world->exchangeKnown(to, sizes);
  for (std::size_t r = 0; r < n; ++r) {
    EXPECT_EQ(from[r].size(), sizes[r]) << "from " << r;
    for (std::byte b : from[r]) EXPECT_EQ(b, static_cast<std::byte>(r)) << "from " << r;
  }
  std::vector<std::vector<std::byte>> all(n, std::vector<std::byte>(2, static_cast<std::byte>(self)));
  const auto back = world->exchange(all);
  for (std::size_t r = 0; r < n; ++r) EXPECT_EQ(back[r], std::vector<std::byte>(2, static_cast<std::byte>(r)));
}

TEST(Halo, EachRankReceivesExactlyTheParticlesWithinTheRadiusOfItsBox) {
  const double dx = 0.02, radius = 2.6 * dx * 1.2;  // a Wendland support of h = 1.3 dx, skin
  const std::vector<Particle> all = cloud(dx);
  const SubdomainBoxes boxes = boxesOf(all, world->size());
  const int self = world->rank();
  std::vector<Particle> owned;
  for (const Particle& p : all)
    if (boxes.owner(p.x) == self) owned.push_back(p);
  std::vector<io::Vec3> x;
  for (const Particle& p : owned) x.push_back(p.x);
  const auto lists = boxes.haloFor(self, x, radius);
  std::vector<std::vector<std::byte>> to(boxes.size());
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    std::vector<Particle> send;
    for (std::size_t i : lists[b]) send.push_back(owned[i]);
    to[b] = pack(send);
  }
  std::vector<Particle> halo;
  for (const auto& message : world->exchange(to))
    for (const Particle& p : unpack(message)) halo.push_back(p);
  std::vector<Particle> expected;
  for (const Particle& p : all)
    if (boxes.owner(p.x) != self && boxes.distance(static_cast<std::size_t>(self), p.x) <= radius)
      expected.push_back(p);
  EXPECT_EQ(ids(halo), ids(expected));
  if (world->size() > 1) {
    EXPECT_GT(halo.size(), 0u);
  }
  // Every owned particle's neighbours within the radius are owned or in the halo.
  std::vector<std::int64_t> local = ids(owned), haloIds = ids(halo);
  local.insert(local.end(), haloIds.begin(), haloIds.end());
  std::sort(local.begin(), local.end());
  for (const Particle& p : owned)
    for (const Particle& q : all) {
      const double dxz = std::hypot(p.x[0] - q.x[0], p.x[2] - q.x[2]);
      if (dxz <= radius) {
        ASSERT_TRUE(std::binary_search(local.begin(), local.end(), q.id)) << q.id;
      }
    }
}

// After the particles move, each sends those another box now owns to that rank: every
// particle ends on exactly one rank, the one whose box owns it.
TEST(Migration, MovedParticlesEndOnTheRankWhoseBoxOwnsThem) {
  const std::vector<Particle> all = cloud(0.02);
  const SubdomainBoxes boxes = boxesOf(all, world->size());
  const int self = world->rank();
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> step(-0.05, 0.05);
  std::vector<Particle> moved = all;  // the same moves on every rank
  for (Particle& p : moved) {
    p.x[0] += step(random);
    p.x[2] += step(random);
  }
  std::vector<std::vector<Particle>> send(boxes.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    if (boxes.owner(all[i].x) == self) send[static_cast<std::size_t>(boxes.owner(moved[i].x))].push_back(moved[i]);
  std::vector<std::vector<std::byte>> to;
  for (const auto& s : send) to.push_back(pack(s));
  std::vector<Particle> mine;
  for (const auto& message : world->exchange(to))
    for (const Particle& p : unpack(message)) mine.push_back(p);
  std::vector<Particle> expected;
  for (const Particle& p : moved)
    if (boxes.owner(p.x) == self) expected.push_back(p);
  EXPECT_EQ(ids(mine), ids(expected));
  EXPECT_EQ(world->sum(static_cast<std::int64_t>(mine.size())), static_cast<std::int64_t>(all.size()));
}

}  // namespace
}  // namespace sph::parallel

int main(int argc, char** argv) {
  sph::parallel::Communicator world;
  sph::parallel::world = &world;
  testing::InitGoogleTest(&argc, argv);
  // One rank reports; every rank's failures still fail mpirun through its exit code.
  if (world.rank() != 0) {
    auto& listeners = testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
