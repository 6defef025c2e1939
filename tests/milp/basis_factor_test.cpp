// Tests of the basis LU with product-form updates (milp/src/detail/basis_factor.h).
// Every FTRAN / BTRAN result is certified against the explicit basis matrix
// (residual B z - b, B^T y - b), and a factorisation that has collected many
// etas is compared with a fresh factorisation of the same basis.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "detail/basis_factor.h"

using duet::milp::detail::BasisFactor;
using duet::milp::detail::ColumnSource;

namespace {

// A random sparse m x n matrix (CSC), entries in [-3, 3] \ (-0.2, 0.2).
struct Csc {
  int m = 0, n = 0;
  std::vector<int> start{0}, index;
  std::vector<double> value;
};

Csc randomMatrix(std::mt19937_64& rng, int m, int n, double density) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Csc a;
  a.m = m;
  a.n = n;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < m; ++i)
      if (u(rng) < density) {
        double v = -3.0 + 6.0 * u(rng);
        if (std::abs(v) < 0.2) v = v < 0 ? -0.2 : 0.2;
        a.index.push_back(i);
        a.value.push_back(v);
      }
    a.start.push_back(static_cast<int>(a.index.size()));
  }
  return a;
}

// Column v of [A -I] added into dense w with factor f.
void addColumn(const Csc& a, int v, double f, std::vector<double>& w) {
  if (v < a.n) {
    for (int k = a.start[v]; k < a.start[v + 1]; ++k) w[a.index[k]] += f * a.value[k];
  } else {
    w[v - a.n] -= f;
  }
}
double dotColumn(const Csc& a, int v, const std::vector<double>& y) {
  if (v >= a.n) return -y[v - a.n];
  double s = 0.0;
  for (int k = a.start[v]; k < a.start[v + 1]; ++k) s += a.value[k] * y[a.index[k]];
  return s;
}

// max |B z - b| / (1 + max |b|) with B = columns `basis` of [A -I].
double ftranResidual(const Csc& a, const std::vector<int>& basis, const std::vector<double>& z,
                     const std::vector<double>& b) {
  std::vector<double> w(static_cast<std::size_t>(a.m), 0.0);
  for (int p = 0; p < a.m; ++p) addColumn(a, basis[p], z[p], w);
  double worst = 0.0, scale = 1.0;
  for (int i = 0; i < a.m; ++i) {
    worst = std::max(worst, std::abs(w[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return worst / scale;
}
double btranResidual(const Csc& a, const std::vector<int>& basis, const std::vector<double>& y,
                     const std::vector<double>& b) {
  double worst = 0.0, scale = 1.0;
  for (int p = 0; p < a.m; ++p) {
    worst = std::max(worst, std::abs(dotColumn(a, basis[p], y) - b[p]));
    scale = std::max(scale, std::abs(b[p]));
  }
  return worst / scale;
}

std::vector<double> randomVector(std::mt19937_64& rng, int m) {
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<double> v(static_cast<std::size_t>(m));
  for (double& x : v) x = u(rng);
  return v;
}

}  // namespace

TEST_CASE("BasisFactor: FTRAN/BTRAN after many eta updates satisfy B z = b and agree with a fresh LU",
          "[milp][lu]") {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0, updates_total = 0;
  for (int inst = 0; inst < 40; ++inst) {
    const int m = 5 + static_cast<int>(u(rng) * 60);
    const int n = m + static_cast<int>(u(rng) * 2 * m);
    const Csc a = randomMatrix(rng, m, n, 2.5 / m + 0.05);
    ColumnSource cols{m, n, &a.start, &a.index, &a.value};
    // start from the slack basis (always nonsingular)
    std::vector<int> basis(static_cast<std::size_t>(m));
    std::vector<char> in_basis(static_cast<std::size_t>(n + m), 0);
    for (int i = 0; i < m; ++i) {
      basis[i] = n + i;
      in_basis[n + i] = 1;
    }
    BasisFactor lu;
    REQUIRE(lu.factorize(cols, basis).empty());
    const int steps = 150;
    for (int step = 0; step < steps; ++step) {
      // a random nonbasic column enters at the position with the largest |alpha_r|
      // among a few random ones (pivots below 0.05 are not used, like a ratio test)
      const int q = static_cast<int>(u(rng) * (n + m)) % (n + m);
      if (in_basis[q]) continue;
      std::vector<double> alpha(static_cast<std::size_t>(m), 0.0);
      addColumn(a, q, 1.0, alpha);
      const std::vector<double> aq = alpha;
      lu.ftran(alpha);
      REQUIRE(ftranResidual(a, basis, alpha, aq) < 1e-9);
      int r = -1;
      for (int t = 0; t < 4; ++t) {
        const int p = static_cast<int>(u(rng) * m) % m;
        if (std::abs(alpha[p]) >= 0.05 && (r < 0 || std::abs(alpha[p]) > std::abs(alpha[r]))) r = p;
      }
      if (r < 0) continue;
      lu.update(r, alpha);
      in_basis[basis[r]] = 0;
      basis[r] = q;
      in_basis[q] = 1;
      ++updates_total;
      // certificates on the updated basis
      const auto b = randomVector(rng, m);
      std::vector<double> z = b, y = b;
      lu.ftran(z);
      lu.btran(y);
      INFO("instance " << inst << " m " << m << " step " << step << " etas " << lu.numUpdates());
      CHECK(ftranResidual(a, basis, z, b) < 1e-8);
      CHECK(btranResidual(a, basis, y, b) < 1e-8);
      // several right-hand sides in one sweep give the same as one by one
      auto b2 = randomVector(rng, m), b3 = randomVector(rng, m);
      std::vector<double> z1 = b, z2 = b2, z3 = b3;
      std::vector<double>* many[3] = {&z1, &z2, &z3};
      lu.ftranMany(many, 3);
      CHECK(ftranResidual(a, basis, z1, b) < 1e-8);
      CHECK(ftranResidual(a, basis, z2, b2) < 1e-8);
      CHECK(ftranResidual(a, basis, z3, b3) < 1e-8);
      ++checked;
    }
    // the factorisation with all its etas against a fresh one of the same basis
    BasisFactor fresh;
    REQUIRE(fresh.factorize(cols, basis).empty());
    REQUIRE(fresh.numUpdates() == 0);
    const auto b = randomVector(rng, m);
    std::vector<double> z = b, zf = b, y = b, yf = b;
    lu.ftran(z);
    fresh.ftran(zf);
    lu.btran(y);
    fresh.btran(yf);
    double dz = 0.0, dy = 0.0, sz = 1.0, sy = 1.0;
    for (int i = 0; i < m; ++i) {
      dz = std::max(dz, std::abs(z[i] - zf[i]));
      dy = std::max(dy, std::abs(y[i] - yf[i]));
      sz = std::max(sz, std::abs(zf[i]));
      sy = std::max(sy, std::abs(yf[i]));
    }
    INFO("instance " << inst << " etas " << lu.numUpdates());
    CHECK(dz / sz < 1e-7);
    CHECK(dy / sy < 1e-7);
  }
  INFO("updates " << updates_total);
  CHECK(checked > 1000);
}

TEST_CASE("BasisFactor: hypersparse FTRAN/BTRAN of sparse right-hand sides satisfy B z = b", "[milp][lu]") {
  // Bases of a few hundred rows that are mostly logicals (many 1 x 1 blocks of
  // the block triangular form) with some structurals (larger blocks), and right-
  // hand sides of 1 to 4 nonzeros: these take the hypersparse path (counted),
  // and dense ones in between send the next few to KLU. Every result is
  // certified on the explicit basis, with and without etas.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::int64_t sparse_before = 0;
  int checked = 0;
  for (int inst = 0; inst < 12; ++inst) {
    const int m = 350 + static_cast<int>(u(rng) * 300);  // the hypersparse path starts at 300 rows
    const int n = m;
    Csc a = randomMatrix(rng, m, n, 3.0 / m);
    // rows of very different sizes, so that KLU's row scaling is not 1
    std::vector<double> row_factor(static_cast<std::size_t>(m));
    for (double& f : row_factor) f = std::pow(10.0, -1.0 + 2.0 * u(rng));
    for (std::size_t k = 0; k < a.index.size(); ++k) a.value[k] *= row_factor[a.index[k]];
    ColumnSource cols{m, n, &a.start, &a.index, &a.value};
    std::vector<int> basis(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) basis[i] = n + i;
    // about a third of the positions take a structural column (kept only if nonsingular)
    for (int p = 0; p < m; ++p)
      if (u(rng) < 0.35) basis[p] = p;
    // dependent columns give way to the logicals of the rows they leave uncovered
    BasisFactor lu;
    int structurals = 0;
    for (int attempt = 0; attempt < 50; ++attempt) {
      const auto bad = lu.factorize(cols, basis);
      if (bad.empty()) break;
      for (const auto& b : bad) basis[b.position] = n + b.row;
    }
    REQUIRE(lu.valid());
    for (int v : basis) structurals += v < n;
    INFO("instance " << inst << " structurals in the basis " << structurals);
    REQUIRE(structurals > m / 5);
    sparse_before = lu.numSparseSolves();
    for (int t = 0; t < 200; ++t) {
      std::vector<double> b(static_cast<std::size_t>(m), 0.0);
      const bool dense = t % 17 == 0;
      const int nz = dense ? m : 1 + static_cast<int>(u(rng) * 4);
      for (int k = 0; k < nz; ++k)
        b[static_cast<int>(u(rng) * m) % m] = dense ? -5.0 + 10.0 * u(rng) : 1.0 + k;
      std::vector<double> z = b, y = b;
      lu.ftran(z);
      lu.btran(y);
      INFO("instance " << inst << " m " << m << " solve " << t << " etas " << lu.numUpdates());
      CHECK(ftranResidual(a, basis, z, b) < 1e-9);
      CHECK(btranResidual(a, basis, y, b) < 1e-9);
      ++checked;
      // every 20 solves a basis change (an eta) at a position with a usable pivot
      if (t % 20 == 19) {
        const int q = static_cast<int>(u(rng) * n) % n;
        if (std::find(basis.begin(), basis.end(), q) != basis.end()) continue;
        std::vector<double> alpha(static_cast<std::size_t>(m), 0.0);
        addColumn(a, q, 1.0, alpha);
        lu.ftran(alpha);
        int r = -1;
        for (int p = 0; p < m; ++p)
          if (std::abs(alpha[p]) >= 0.1 && (r < 0 || std::abs(alpha[p]) > std::abs(alpha[r]))) r = p;
        if (r < 0) continue;
        lu.update(r, alpha);
        basis[r] = q;
      }
    }
    INFO("instance " << inst << " sparse solves " << lu.numSparseSolves() - sparse_before);
    CHECK(lu.numSparseSolves() - sparse_before > 100);
  }
  CHECK(checked == 12 * 200);
}

TEST_CASE("BasisFactor: a dependent column is reported with an uncovered row", "[milp][lu]") {
  // B = [a, a, -e_2]: columns 0 and 1 are equal, row 0 or 1 is left uncovered
  Csc a;
  a.m = 3;
  a.n = 2;
  a.start = {0, 2, 4};
  a.index = {0, 1, 0, 1};
  a.value = {1.0, 2.0, 1.0, 2.0};
  ColumnSource cols{3, 2, &a.start, &a.index, &a.value};
  BasisFactor lu;
  const auto bad = lu.factorize(cols, {0, 1, 4});
  REQUIRE(bad.size() == 1);
  CHECK((bad[0].position == 0 || bad[0].position == 1));
  CHECK((bad[0].row == 0 || bad[0].row == 1));
  CHECK_FALSE(lu.valid());
  // the repaired basis (the dependent position replaced by that row's logical) factorises
  std::vector<int> repaired = {0, 1, 4};
  repaired[bad[0].position] = 2 + bad[0].row;
  CHECK(lu.factorize(cols, repaired).empty());
  CHECK(lu.valid());
}
