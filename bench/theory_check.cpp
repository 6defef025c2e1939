// Theory check for paper Section VII (Fig. 5, Lemma 5): synchronous two-arm
// transfers on a unit square table with disc radius r = 0 and pick_drop = 0.
//
// Let l be the length of a transfer whose start and goal are independent and
// uniform in the unit square. Its density is the classical square line-picking
// density (e.g. Weisstein, "Square Line Picking", MathWorld; Ghosh 1951):
//
//     f(l) = 2 l (pi - 4 l + l^2)                                   0 <= l <= 1
//     f(l) = 2 l (4 sqrt(l^2 - 1) - (l^2 + 2 - pi) - 4 arcsec(l))   1 <= l <= sqrt 2
//
// with mean E[l] = (2 + sqrt 2 + 5 ln(1 + sqrt 2)) / 15 ~ 0.5214 (the paper's
// 0.52 c_t per transfer). Two random transfers run synchronously cost
// max(l1, l2), whose density is 2 f(l) F(l), so
//
//     E[max(l1, l2)] = integral_0^sqrt2 2 l f(l) F(l) dl   (paper: ~0.663)
//
// and the ratio of n/2 random synchronous pairs to a single arm doing all n
// transfers is E[max] / (2 E[l]) (paper: ~0.636). This program computes both
// by numerical integration (composite Simpson, F accumulated on the same grid)
// and by Monte Carlo, and measures the same ratio for TOM's pairing: the
// minimum-weight perfect matching on cost max(l_i, l_j) (duet::core matching).
//
// Output: CSV on stdout (or --csv FILE): rows `quantity,n,value,reference`.
// Usage: theory_check [--seed S] [--samples N] [--csv FILE]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "duet/core/matching.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

/// SplitMix64: small, portable, identical on every machine.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

/// The paper's p(l) (Lemma 5), written as printed there except for the l^2
/// coefficient on [0, 1]: the text reads 2 pi l - 8 pi l^2 + 2 l^3, which is
/// negative for l > 1/4 and does not integrate to 1; the square line-picking
/// density has 8 l^2 (the output's `density_mass_printed` row shows the mass of
/// the printed form). On [1, sqrt 2] the printed form is used as it stands.
double density(double l) {
  if (l <= 0.0) return 0.0;
  if (l <= 1.0) return 2.0 * kPi * l - 8.0 * l * l + 2.0 * l * l * l;
  if (l >= std::sqrt(2.0)) return 0.0;
  return 4.0 * l * std::asin(1.0 / l) - 4.0 * l * std::acos(1.0 / l) + 8.0 * l * std::sqrt(l * l - 1.0) -
         2.0 * l * l * l - 4.0 * l;
}

double densityAsPrinted(double l) {
  if (l <= 1.0) return 2.0 * kPi * l - 8.0 * kPi * l * l + 2.0 * l * l * l;
  return density(l);
}

/// Composite Simpson weights of n (even) panels on [a, b], at n + 1 nodes.
struct Grid {
  std::vector<double> node, weight;
};
Grid simpson(double a, double b, int n) {
  Grid g;
  const double h = (b - a) / n;
  for (int i = 0; i <= n; ++i) {
    g.node.push_back(a + i * h);
    g.weight.push_back(h / 3.0 * ((i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0)));
  }
  return g;
}

/// E[max(l1, l2)] as the paper's double integral of max(l1, l2) p(l1) p(l2),
/// by a tensor Simpson rule on the pieces [0,1] and [1, sqrt 2] of each axis.
double doubleIntegralMeanMax(int n) {
  Grid g = simpson(0.0, 1.0, n);
  Grid g2 = simpson(1.0, std::sqrt(2.0), n);
  g.node.insert(g.node.end(), g2.node.begin(), g2.node.end());
  g.weight.insert(g.weight.end(), g2.weight.begin(), g2.weight.end());
  std::vector<double> p(g.node.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = density(g.node[i]);
  double sum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j)
      sum += g.weight[i] * g.weight[j] * std::max(g.node[i], g.node[j]) * p[i] * p[j];
  return sum;
}

struct Integrals {
  double mass, mean, mean_max;
};

/// Simpson's rule on [0, 1] and [1, sqrt 2] separately (f has a kink at 1),
/// with F(l) obtained by integrating f on the same fine grid (trapezoid on a
/// grid 2000x finer than needed; the error is far below the 0.01 asked).
Integrals integrate(int panels) {
  Integrals r{0, 0, 0};
  double cdf = 0.0;
  const double edges[3] = {0.0, 1.0, std::sqrt(2.0)};
  for (int part = 0; part < 2; ++part) {
    const double a = edges[part], b = edges[part + 1];
    const int n = panels;  // even
    const double h = (b - a) / n;
    double prev_f = density(a);
    std::vector<double> F(static_cast<std::size_t>(n) + 1), fl(static_cast<std::size_t>(n) + 1);
    F[0] = cdf;
    fl[0] = prev_f;
    for (int i = 1; i <= n; ++i) {
      const double l = a + i * h;
      const double f = density(l);
      // Simpson on the sub-panel [l-h, l] using its midpoint.
      cdf += h / 6.0 * (prev_f + 4.0 * density(l - 0.5 * h) + f);
      F[i] = cdf;
      fl[i] = f;
      prev_f = f;
    }
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const double l = a + i * h;
      r.mass += w * h / 3.0 * fl[i];
      r.mean += w * h / 3.0 * l * fl[i];
      r.mean_max += w * h / 3.0 * 2.0 * l * fl[i] * F[i];
    }
  }
  return r;
}

double randomLength(Rng& rng) {
  const double x0 = rng.uniform(), y0 = rng.uniform(), x1 = rng.uniform(), y1 = rng.uniform();
  return std::hypot(x1 - x0, y1 - y0);
}

}  // namespace

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  long samples = 2000000;
  std::string csv;
  bool verify = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seed") && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc)
      samples = std::strtol(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--csv") && i + 1 < argc)
      csv = argv[++i];
    else if (!std::strcmp(argv[i], "--verify"))
      verify = true;
    else if (!std::strcmp(argv[i], "--help")) {
      std::puts(
          "usage: theory_check [--seed S] [--samples N] [--csv FILE] [--verify]\n"
          "Paper Section VII: E[max(l1,l2)] (~0.663) and the random-pairing ratio (~0.636),\n"
          "by numerical integration and Monte Carlo, and TOM's pairing ratio as n grows.\n"
          "--verify: exit 1 unless every estimate of 0.663 and 0.636 is within 0.01.");
      return 0;
    } else {
      std::fprintf(stderr, "theory_check: unknown argument '%s' (see --help)\n", argv[i]);
      return 2;
    }
  }
  FILE* out = stdout;
  if (!csv.empty()) {
    out = std::fopen(csv.c_str(), "w");
    if (!out) {
      std::fprintf(stderr, "theory_check: cannot write %s\n", csv.c_str());
      return 2;
    }
  }
  std::fprintf(out, "quantity,n,value,reference\n");
  const Integrals in = integrate(20000);
  const double closed_mean = (2.0 + std::sqrt(2.0) + 5.0 * std::log(1.0 + std::sqrt(2.0))) / 15.0;
  std::fprintf(out, "density_mass_integral,0,%.6f,1\n", in.mass);
  std::fprintf(out, "mean_length_integral,0,%.6f,%.6f\n", in.mean, closed_mean);
  std::fprintf(out, "mean_max_integral,0,%.6f,0.663\n", in.mean_max);
  std::fprintf(out, "ratio_random_integral,0,%.6f,0.636\n", in.mean_max / (2.0 * in.mean));
  std::fprintf(out, "mean_max_double_integral,0,%.6f,0.663\n", doubleIntegralMeanMax(2000));
  {
    const Grid g = simpson(0.0, 1.0, 2000), g2 = simpson(1.0, std::sqrt(2.0), 2000);
    double mass = 0.0;
    for (std::size_t i = 0; i < g.node.size(); ++i) mass += g.weight[i] * densityAsPrinted(g.node[i]);
    for (std::size_t i = 0; i < g2.node.size(); ++i) mass += g2.weight[i] * densityAsPrinted(g2.node[i]);
    std::fprintf(out, "density_mass_printed,0,%.6f,1\n", mass);
  }

  Rng rng{seed};
  double sum = 0.0, sum_max = 0.0;
  for (long s = 0; s < samples; ++s) {
    const double a = randomLength(rng), b = randomLength(rng);
    sum += a + b;
    sum_max += std::max(a, b);
  }
  const double mc_mean = sum / (2.0 * samples), mc_max = sum_max / samples;
  std::fprintf(out, "mean_length_montecarlo,0,%.6f,%.6f\n", mc_mean, closed_mean);
  std::fprintf(out, "mean_max_montecarlo,0,%.6f,0.663\n", mc_max);
  std::fprintf(out, "ratio_random_montecarlo,0,%.6f,0.636\n", mc_max / (2.0 * mc_mean));

  // Ratio of synchronous transfer cost to single-arm transfer cost as n grows:
  // random pairing (consecutive objects paired) and TOM's optimal pairing.
  for (int n : {2, 4, 8, 16, 32, 64, 128, 256}) {
    const int reps = std::max(20, 4096 / n);
    double single = 0.0, random_pairs = 0.0, tom_pairs = 0.0;
    for (int rep = 0; rep < reps; ++rep) {
      std::vector<double> l(static_cast<std::size_t>(n));
      for (double& v : l) v = randomLength(rng);
      std::vector<double> c(static_cast<std::size_t>(n) * n, 0.0);
      for (int i = 0; i < n; ++i) {
        single += l[i];
        for (int j = 0; j < n; ++j) c[static_cast<std::size_t>(i) * n + j] = std::max(l[i], l[j]);
      }
      for (int i = 0; i + 1 < n; i += 2) random_pairs += std::max(l[i], l[i + 1]);
      const auto m = duet::core::MinWeightPerfectMatching::solve(n, c);
      tom_pairs += m.cost;
      // Independent check: for cost max(l_i, l_j) pairing the sorted lengths
      // consecutively is optimal (exchange argument), so both must agree.
      std::vector<double> sorted = l;
      std::sort(sorted.begin(), sorted.end());
      double consecutive = 0.0;
      for (int i = 1; i < n; i += 2) consecutive += sorted[i];
      if (std::abs(consecutive - m.cost) > 1e-9 * (1.0 + consecutive)) {
        std::fprintf(stderr, "theory_check: matching %.12g differs from sorted pairing %.12g\n", m.cost,
                     consecutive);
        return 1;
      }
    }
    std::fprintf(out, "ratio_random_pairing,%d,%.6f,0.636\n", n, random_pairs / single);
    std::fprintf(out, "ratio_tom_pairing,%d,%.6f,0.5\n", n, tom_pairs / single);
  }
  if (out != stdout) std::fclose(out);
  if (verify) {
    const double checks[][2] = {{in.mean_max, 0.663},
                                {doubleIntegralMeanMax(400), 0.663},
                                {mc_max, 0.663},
                                {in.mean_max / (2.0 * in.mean), 0.636},
                                {mc_max / (2.0 * mc_mean), 0.636}};
    for (const auto& c : checks) {
      if (std::abs(c[0] - c[1]) > 0.01) {
        std::fprintf(stderr, "theory_check: %.6f is not within 0.01 of %.3f\n", c[0], c[1]);
        return 1;
      }
    }
    std::fprintf(stderr, "theory_check: all estimates within 0.01 of 0.663 / 0.636\n");
  }
  return 0;
}
