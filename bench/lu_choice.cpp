// bench/lu_choice: KLU versus UMFPACK on optimal simplex bases of Netlib LPs.
//
// For each MPS file: solve with duet's dual simplex, take the optimal basis
// B (columns of [A -I]), then time, averaged over `reps` repetitions,
//   factor  = symbolic analysis + numeric factorisation of B,
//   solve   = one solve B x = b plus one B^T y = c (dense right-hand sides),
// for KLU (AMD + BTF, partial pivoting) and UMFPACK (COLAMD, default
// strategy). Prints CSV: instance,m,nnzB,klu_factor_ms,klu_solve_ms,
// umf_factor_ms,umf_solve_ms. Used for docs/lp-engine.md (choice of LU).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <klu.h>
#include <umfpack.h>

#include "duet/milp/dual_simplex.h"
#include "duet/milp/mps.h"

using namespace duet::milp;
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: lu_choice FILE.mps...\n");
    return 2;
  }
  const int reps = 20;
  std::printf("instance,m,nnzB,klu_factor_ms,klu_solve_ms,umf_factor_ms,umf_solve_ms\n");
  for (int a = 1; a < argc; ++a) {
    const LpModel lp = readMps(argv[a]);
    DualSimplex s;
    s.load(lp);
    const LpResult r = s.solve();
    if (r.status != LpStatus::kOptimal) continue;
    const int m = lp.numRows(), n = lp.numCols();
    std::vector<int> bp{0}, bi;
    std::vector<double> bx;
    for (int v : s.basicVariables()) {
      if (v < n) {
        for (int k = lp.a.start[v]; k < lp.a.start[v + 1]; ++k) {
          bi.push_back(lp.a.index[k]);
          bx.push_back(lp.a.value[k]);
        }
      } else {
        bi.push_back(v - n);
        bx.push_back(-1.0);
      }
      bp.push_back(static_cast<int>(bi.size()));
    }
    // UMFPACK wants sorted row indices inside each column
    for (int j = 0; j < m; ++j) {
      std::vector<std::pair<int, double>> e;
      for (int k = bp[j]; k < bp[j + 1]; ++k) e.emplace_back(bi[k], bx[k]);
      std::sort(e.begin(), e.end());
      for (int k = bp[j]; k < bp[j + 1]; ++k) {
        bi[k] = e[k - bp[j]].first;
        bx[k] = e[k - bp[j]].second;
      }
    }
    std::vector<double> rhs(m, 1.0), sol(m);
    // KLU
    klu_common kc;
    klu_defaults(&kc);
    double kf = 0, ks = 0;
    for (int t = 0; t < reps; ++t) {
      auto t0 = Clock::now();
      klu_symbolic* sym = klu_analyze(m, bp.data(), bi.data(), &kc);
      klu_numeric* num = klu_factor(bp.data(), bi.data(), bx.data(), sym, &kc);
      auto t1 = Clock::now();
      std::vector<double> b1(m, 1.0), b2(m, 1.0);
      klu_solve(sym, num, m, 1, b1.data(), &kc);
      klu_tsolve(sym, num, m, 1, b2.data(), &kc);
      auto t2 = Clock::now();
      kf += std::chrono::duration<double, std::milli>(t1 - t0).count();
      ks += std::chrono::duration<double, std::milli>(t2 - t1).count();
      klu_free_numeric(&num, &kc);
      klu_free_symbolic(&sym, &kc);
    }
    // UMFPACK
    double uf = 0, us = 0;
    for (int t = 0; t < reps; ++t) {
      void *sym = nullptr, *num = nullptr;
      auto t0 = Clock::now();
      int st = umfpack_di_symbolic(m, m, bp.data(), bi.data(), bx.data(), &sym, nullptr, nullptr);
      if (st == UMFPACK_OK) st = umfpack_di_numeric(bp.data(), bi.data(), bx.data(), sym, &num, nullptr, nullptr);
      if (st != UMFPACK_OK) std::fprintf(stderr, "umfpack status %d\n", st);
      auto t1 = Clock::now();
      umfpack_di_solve(UMFPACK_A, bp.data(), bi.data(), bx.data(), sol.data(), rhs.data(), num, nullptr, nullptr);
      umfpack_di_solve(UMFPACK_At, bp.data(), bi.data(), bx.data(), sol.data(), rhs.data(), num, nullptr, nullptr);
      auto t2 = Clock::now();
      uf += std::chrono::duration<double, std::milli>(t1 - t0).count();
      us += std::chrono::duration<double, std::milli>(t2 - t1).count();
      umfpack_di_free_numeric(&num);
      umfpack_di_free_symbolic(&sym);
    }
    std::string name = argv[a];
    name = name.substr(name.find_last_of('/') + 1);
    std::printf("%s,%d,%zu,%.3f,%.4f,%.3f,%.4f\n", name.c_str(), m, bi.size(), kf / reps, ks / reps, uf / reps, us / reps);
  }
  return 0;
}
