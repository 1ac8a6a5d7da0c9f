// The packed, vectorised pair kernel and the record sums against the contact law written out
// pair by pair from the unpacked state: equal to the bit on random pairs (touching, separated,
// sliding, sticking, coincident), for every start and length that leaves a scalar tail, and in the
// per-element sums. The controls show a one-ulp change of the step or a changed order of the
// sums is seen.
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <random>
#include <vector>

#include "sim/contact_law.hpp"
#include "sim/pair_kernel.hpp"
#include "sim/pair_list.hpp"
#include "sim/species.hpp"

namespace rootdem {

namespace {

constexpr std::size_t kElements = 64;

struct Bed {
  Particles particles;
  PairList pairs;
  std::vector<ContactParams> table = std::vector<ContactParams>(SpeciesTable::kMaxSpecies * SpeciesTable::kMaxSpecies);
};

// Elements near each other with random motion, two species, every pair within 2.5 mm listed; a
// few coincident centres and shear springs past their Coulomb limit.
Bed random_bed(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Bed b;
  b.particles.resize(kElements);
  auto& s = b.particles.state;
  auto& p = b.particles.props;
  for (std::size_t i = 0; i < kElements; ++i) {
    s.x[i] = 0.01 * u(rng);
    s.y[i] = 0.01 * u(rng);
    if (i % 17 == 5) {  // coincident with the previous element
      s.x[i] = s.x[i - 1];
      s.y[i] = s.y[i - 1];
    }
    s.vx[i] = u(rng) - 0.5;
    s.vy[i] = u(rng) - 0.5;
    s.w[i] = 200 * (u(rng) - 0.5);
    p.radius_m[i] = 0.0003 + 0.0007 * u(rng);
    p.species[i] = static_cast<std::uint8_t>(i % 2);
  }
  for (std::size_t a = 0; a < 2; ++a)
    for (std::size_t c = 0; c < 2; ++c)
      b.table[a * SpeciesTable::kMaxSpecies + c] = {1e5 * (1 + double(a + c)), 4e4, 3.0 + double(a), 1.5, 0.3 + 0.1 * double(c)};
  PairList& L = b.pairs;
  L.offset.assign(kElements + 1, 0);
  for (std::size_t i = 0; i < kElements; ++i) {
    for (std::size_t j = i + 1; j < kElements; ++j)
      if (std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]) < 0.0025) L.partner.push_back(static_cast<std::uint32_t>(j));
    L.offset[i + 1] = static_cast<std::uint32_t>(L.partner.size());
  }
  finish_pair_list(L, kElements, p);
  L.shear_N.resize(L.pairs());
  for (auto& e : L.shear_N) e = 5.0 * (u(rng) - 0.5);  // some beyond μ·e_n: sliding
  return b;
}

// The law on pair k from the unpacked state, as the kernel's comment defines it. Not SLP-vectorised:
// GCC 12 at -O3 -march=x86-64-v3 fuses the two force components below into one vfmaddsub even
// under -ffp-contract=off (seen in this test's object code), a one-ulp difference from the law.
[[gnu::optimize("no-tree-slp-vectorize")]] std::array<double, 4> reference_record(const Bed& b, std::size_t k, double dt, double& shear) {
  const auto& s = b.particles.state;
  const auto& p = b.particles.props;
  const std::uint32_t i = b.pairs.lower[k], j = b.pairs.partner[k];
  const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i];
  const double d = std::sqrt(dx * dx + dy * dy);
  const double inv = 1.0 / std::max(d, 1e-300);
  const double nx = dx * inv, ny = dy * inv;
  const double dvx = s.vx[j] - s.vx[i], dvy = s.vy[j] - s.vy[i];
  const double vn = dvx * nx + dvy * ny;
  const double vt = -dvx * ny + dvy * nx - (s.w[i] * p.radius_m[i] + s.w[j] * p.radius_m[j]);
  const ContactForce f = voigt_contact(b.table[b.pairs.kind[k]], p.radius_m[i] + p.radius_m[j] - d, vn, vt, dt, shear);
  return {-f.normal_N * nx - f.shear_N * ny, -f.normal_N * ny + f.shear_N * nx, f.shear_N, 0.0};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Pairs [begin, end) through the kernel against the reference; returns the differing doubles.
int mismatches(Bed b, std::size_t begin, std::size_t end, double kernel_dt, double reference_dt) {
  std::vector<double> shear = b.pairs.shear_N;
  PairKinematicRows rows;
  rows.resize(kElements);
  pack_pair_rows(0, kElements, b.particles.state, b.particles.props, rows);
  pair_kernel(begin, end, rows, b.pairs, b.table.data(), kernel_dt);
  int bad = 0;
  for (std::size_t k = begin; k < end; ++k) {
    const auto want = reference_record(b, k, reference_dt, shear[k]);
    for (std::size_t c = 0; c < 4; ++c) bad += !same_bits(b.pairs.force[PairList::kForceStride * k + c], want[c]);
    bad += !same_bits(b.pairs.shear_N[k], shear[k]);
  }
  return bad;
}

}  // namespace

TEST(PairKernel, EqualsTheContactLawToTheBitForEveryStartAndTail) {
  const Bed b = random_bed(7);
  const std::size_t n = b.pairs.pairs();
  ASSERT_GT(n, 40u);
  int touching = 0, sliding = 0;
  for (std::size_t k = 0; k < n; ++k) {
    double shear = b.pairs.shear_N[k];
    reference_record(b, k, 1e-5, shear);  // the updated (capped) shear spring
    const auto& p = b.particles.props;
    const auto& s = b.particles.state;
    const std::uint32_t i = b.pairs.lower[k], j = b.pairs.partner[k];
    const double overlap = p.radius_m[i] + p.radius_m[j] - std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]);
    const ContactParams& c = b.table[b.pairs.kind[k]];
    touching += overlap > 0;
    sliding += overlap > 0 && std::fabs(std::fabs(shear) - c.mu * c.kn_N_m * overlap) < 1e-12 * (1 + std::fabs(shear));
  }
  ASSERT_GT(touching, 5) << "the random bed must hold touching pairs";
  ASSERT_GT(sliding, 0) << "and pairs past their Coulomb limit";
  for (std::size_t begin = 0; begin < 4; ++begin)
    for (std::size_t len = 0; len <= 9; ++len) EXPECT_EQ(mismatches(b, begin, begin + len, 1e-5, 1e-5), 0) << begin << "+" << len;
  EXPECT_EQ(mismatches(b, 0, n, 1e-5, 1e-5), 0);
}

TEST(PairKernel, ControlAStepOneUlpOffIsSeen) {
  const Bed b = random_bed(7);
  EXPECT_GT(mismatches(b, 0, b.pairs.pairs(), 1e-5, std::nextafter(1e-5, 1.0)), 0);
}

// The sum of records equals the scalar sum in list order: own pairs, then reverse pairs negated.
TEST(PairKernel, RecordSumsEqualTheScalarSumInListOrder) {
  Bed b = random_bed(11);
  PairKinematicRows rows;
  rows.resize(kElements);
  pack_pair_rows(0, kElements, b.particles.state, b.particles.props, rows);
  pair_kernel(0, b.pairs.pairs(), rows, b.pairs, b.table.data(), 1e-5);
  const PairList& L = b.pairs;
  int bad = 0, reversed_order_bad = 0;
  for (std::uint32_t i = 0; i < kElements; ++i) {
    double fx = 0.25, fy = -9.81e-4;
    const double ts = add_pair_forces(L, i, fx, fy);
    double rx = 0.25, ry = -9.81e-4, rt = 0, qx = 0.25;
    for (std::uint32_t k = L.offset[i]; k < L.offset[i + 1]; ++k) {
      rx += L.force[4 * k];
      ry += L.force[4 * k + 1];
      rt += L.force[4 * k + 2];
    }
    for (std::uint32_t q = L.rev_offset[i]; q < L.rev_offset[i + 1]; ++q) {
      const std::uint32_t k = L.rev_pair[q];
      rx -= L.force[4 * k];
      ry -= L.force[4 * k + 1];
      rt += L.force[4 * k + 2];
    }
    // Control: the same terms, reverse pairs first.
    for (std::uint32_t q = L.rev_offset[i]; q < L.rev_offset[i + 1]; ++q) qx -= L.force[4 * L.rev_pair[q]];
    for (std::uint32_t k = L.offset[i]; k < L.offset[i + 1]; ++k) qx += L.force[4 * k];
    bad += !same_bits(fx, rx) + !same_bits(fy, ry) + !same_bits(ts, rt);
    reversed_order_bad += !same_bits(qx, rx);
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(reversed_order_bad, 0) << "control: a changed order of the additions must show";
}

}  // namespace rootdem
