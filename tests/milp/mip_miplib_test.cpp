// MIPLIB 3 against the published optima (../shared/data/miplib/optima.tsv).
// Instances in cbc-solved.tsv must be solved to the optimum (rel 1e-6) within
// the time limit; the others must end with a valid bound and incumbent, and
// their final gap is reported. [miplib] is a small CI subset; [miplib-full]
// has all 54 (ctest labels miplib-full;full).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "../support/shared_data.h"
#include "duet/base/termination.h"
#include "duet/milp/mip_solver.h"
#include "duet/milp/mps.h"

namespace {

using namespace duet::milp;

const std::filesystem::path kDir = std::filesystem::path(DUET_DATA_DIR) / "miplib";

std::map<std::string, std::string> readColumn(const std::filesystem::path& file, int column) {
  std::map<std::string, std::string> out;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string field, name;
    for (int c = 0; std::getline(ss, field, '\t'); ++c) {
      if (c == 0) name = field;
      if (c == column) out[name] = field;
    }
  }
  return out;
}

/// Independent check of rows, bounds and integrality (relative tolerance).
bool feasible(const LpModel& m, const std::vector<double>& x, double tol) {
  if (static_cast<int>(x.size()) != m.numCols()) return false;
  for (int j = 0; j < m.numCols(); ++j) {
    if (x[j] < m.col_lower[j] - tol * std::max(1.0, std::abs(m.col_lower[j]))) return false;
    if (x[j] > m.col_upper[j] + tol * std::max(1.0, std::abs(m.col_upper[j]))) return false;
    if (m.is_integer[j] && std::abs(x[j] - std::round(x[j])) > 1e-9) return false;
  }
  std::vector<double> act(static_cast<std::size_t>(m.numRows()), 0.0);
  for (int j = 0; j < m.numCols(); ++j)
    for (int e = m.a.start[j]; e < m.a.start[j + 1]; ++e) act[m.a.index[e]] += m.a.value[e] * x[j];
  for (int i = 0; i < m.numRows(); ++i) {
    if (act[i] < m.row_lower[i] - tol * std::max(1.0, std::abs(m.row_lower[i]))) return false;
    if (act[i] > m.row_upper[i] + tol * std::max(1.0, std::abs(m.row_upper[i]))) return false;
  }
  return true;
}

void solveMiplib(const std::string& name, double time_limit_s) {
  const std::filesystem::path file = kDir / (name + ".mps");
  if (!duet::testing::haveSharedData(file)) return;
  const auto optima = readColumn(kDir / "optima.tsv", 4);
  const auto cbc = readColumn(kDir / "cbc-solved.tsv", 1);
  REQUIRE(optima.count(name) == 1);
  const double opt = std::stod(optima.at(name));
  const bool must_solve = cbc.count(name) == 1 && cbc.at(name) == "optimal";
  const LpModel model = readMps(file);
  MipSolver::Options o;
  o.time_limit_s = time_limit_s;
  MipSolver solver(o);
  const MipResult r = solver.solve(model);
  const double tol = 1e-6 * std::max(1.0, std::abs(opt));
  INFO(name << ": status " << duet::toString(r.status) << ", objective " << r.objective << ", bound "
            << r.bound << ", optimum " << opt << ", nodes " << r.nodes << ", " << r.time_s << " s");
  if (r.has_solution) {
    CHECK(feasible(model, r.x, 1e-6));
    CHECK(model.objectiveValue(r.x) == Approx(r.objective).margin(tol));
    CHECK(r.objective >= opt - tol);  // no incumbent better than the optimum
  }
  CHECK(r.bound <= opt + tol);  // the bound is valid
  if (must_solve) {
    REQUIRE(r.status == MipStatus::kOptimal);
    CHECK(std::abs(r.objective - opt) <= tol);
  } else {
    CHECK((r.status == MipStatus::kOptimal || r.status == MipStatus::kTimeLimit));
    if (r.status == MipStatus::kOptimal) CHECK(std::abs(r.objective - opt) <= tol);
    WARN(name << " (not in cbc-solved.tsv): " << duet::toString(r.status) << ", gap " << 100.0 * r.gap
              << "% after " << r.time_s << " s, " << r.nodes << " nodes");
  }
}

/// A MIPLIB instance that does not solve in a minute, stopped by a Termination
/// after 1 s: status time_limit within a second of slack (the machine may be
/// loaded), a feasible incumbent and a valid bound.
void stopMiplib(const std::string& name) {
  const std::filesystem::path file = kDir / (name + ".mps");
  if (!duet::testing::haveSharedData(file)) return;
  const auto optima = readColumn(kDir / "optima.tsv", 4);
  REQUIRE(optima.count(name) == 1);
  const double opt = std::stod(optima.at(name));
  const LpModel model = readMps(file);
  MipSolver::Options o;
  const double limit = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  o.termination = duet::Termination::after(limit);
  const MipResult r = MipSolver(o).solve(model);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  INFO(name << ": status " << duet::toString(r.status) << ", objective " << r.objective << ", bound "
            << r.bound << ", nodes " << r.nodes << ", " << elapsed << " s");
  CHECK(r.status == MipStatus::kTimeLimit);
  CHECK(elapsed < limit + 1.0);
  const double tol = 1e-6 * std::max(1.0, std::abs(opt));
  REQUIRE(r.has_solution);
  CHECK(feasible(model, r.x, 1e-6));
  CHECK(model.objectiveValue(r.x) == Approx(r.objective).margin(tol));
  CHECK(r.objective >= opt - tol);
  CHECK(r.bound <= opt + tol);
  CHECK(r.bound <= r.objective);
}

}  // namespace

TEST_CASE("miplib-ci markshare1 stopped by a 1 s termination", "[miplib]") { stopMiplib("markshare1"); }
TEST_CASE("miplib-ci p0033", "[miplib]") { solveMiplib("p0033", 120.0); }
TEST_CASE("miplib-ci egout", "[miplib]") { solveMiplib("egout", 120.0); }
TEST_CASE("miplib-ci gt2", "[miplib]") { solveMiplib("gt2", 120.0); }
TEST_CASE("miplib-ci vpm1", "[miplib]") { solveMiplib("vpm1", 120.0); }
TEST_CASE("miplib-ci p0548", "[miplib]") { solveMiplib("p0548", 120.0); }
TEST_CASE("miplib-ci khb05250", "[miplib]") { solveMiplib("khb05250", 120.0); }
TEST_CASE("miplib-ci air03", "[miplib]") { solveMiplib("air03", 120.0); }
TEST_CASE("miplib-ci gen", "[miplib]") { solveMiplib("gen", 120.0); }
TEST_CASE("miplib-ci flugpl", "[miplib]") { solveMiplib("flugpl", 120.0); }

TEST_CASE("miplib p0033", "[miplib-full]") { solveMiplib("p0033", 600.0); }
TEST_CASE("miplib p0201", "[miplib-full]") { solveMiplib("p0201", 600.0); }
TEST_CASE("miplib p0282", "[miplib-full]") { solveMiplib("p0282", 600.0); }
TEST_CASE("miplib p0548", "[miplib-full]") { solveMiplib("p0548", 600.0); }
TEST_CASE("miplib p2756", "[miplib-full]") { solveMiplib("p2756", 600.0); }
TEST_CASE("miplib lseu", "[miplib-full]") { solveMiplib("lseu", 600.0); }
TEST_CASE("miplib mod008", "[miplib-full]") { solveMiplib("mod008", 600.0); }
TEST_CASE("miplib mod010", "[miplib-full]") { solveMiplib("mod010", 600.0); }
TEST_CASE("miplib stein27", "[miplib-full]") { solveMiplib("stein27", 600.0); }
TEST_CASE("miplib stein45", "[miplib-full]") { solveMiplib("stein45", 600.0); }
TEST_CASE("miplib egout", "[miplib-full]") { solveMiplib("egout", 600.0); }
TEST_CASE("miplib enigma", "[miplib-full]") { solveMiplib("enigma", 600.0); }
TEST_CASE("miplib flugpl", "[miplib-full]") { solveMiplib("flugpl", 600.0); }
TEST_CASE("miplib bell3a", "[miplib-full]") { solveMiplib("bell3a", 600.0); }
TEST_CASE("miplib bell5", "[miplib-full]") { solveMiplib("bell5", 600.0); }
TEST_CASE("miplib gt2", "[miplib-full]") { solveMiplib("gt2", 600.0); }
TEST_CASE("miplib khb05250", "[miplib-full]") { solveMiplib("khb05250", 600.0); }
TEST_CASE("miplib misc03", "[miplib-full]") { solveMiplib("misc03", 600.0); }
TEST_CASE("miplib misc06", "[miplib-full]") { solveMiplib("misc06", 600.0); }
TEST_CASE("miplib misc07", "[miplib-full]") { solveMiplib("misc07", 600.0); }
TEST_CASE("miplib rgn", "[miplib-full]") { solveMiplib("rgn", 600.0); }
TEST_CASE("miplib vpm1", "[miplib-full]") { solveMiplib("vpm1", 600.0); }
TEST_CASE("miplib vpm2", "[miplib-full]") { solveMiplib("vpm2", 600.0); }
TEST_CASE("miplib pk1", "[miplib-full]") { solveMiplib("pk1", 600.0); }
TEST_CASE("miplib pp08a", "[miplib-full]") { solveMiplib("pp08a", 600.0); }
TEST_CASE("miplib pp08aCUTS", "[miplib-full]") { solveMiplib("pp08aCUTS", 600.0); }
TEST_CASE("miplib qnet1", "[miplib-full]") { solveMiplib("qnet1", 600.0); }
TEST_CASE("miplib qnet1_o", "[miplib-full]") { solveMiplib("qnet1_o", 600.0); }
TEST_CASE("miplib fixnet6", "[miplib-full]") { solveMiplib("fixnet6", 600.0); }
TEST_CASE("miplib dcmulti", "[miplib-full]") { solveMiplib("dcmulti", 600.0); }
TEST_CASE("miplib blend2", "[miplib-full]") { solveMiplib("blend2", 600.0); }
TEST_CASE("miplib gesa2", "[miplib-full]") { solveMiplib("gesa2", 600.0); }
TEST_CASE("miplib set1ch", "[miplib-full]") { solveMiplib("set1ch", 600.0); }
TEST_CASE("miplib air03", "[miplib-full]") { solveMiplib("air03", 600.0); }
TEST_CASE("miplib 10teams", "[miplib-full]") { solveMiplib("10teams", 600.0); }
TEST_CASE("miplib markshare1", "[miplib-full]") { solveMiplib("markshare1", 600.0); }
TEST_CASE("miplib markshare2", "[miplib-full]") { solveMiplib("markshare2", 600.0); }
TEST_CASE("miplib fiber", "[miplib-full]") { solveMiplib("fiber", 600.0); }
TEST_CASE("miplib gen", "[miplib-full]") { solveMiplib("gen", 600.0); }
TEST_CASE("miplib gesa2_o", "[miplib-full]") { solveMiplib("gesa2_o", 600.0); }
TEST_CASE("miplib gesa3", "[miplib-full]") { solveMiplib("gesa3", 600.0); }
TEST_CASE("miplib gesa3_o", "[miplib-full]") { solveMiplib("gesa3_o", 600.0); }
TEST_CASE("miplib l152lav", "[miplib-full]") { solveMiplib("l152lav", 600.0); }
TEST_CASE("miplib mas74", "[miplib-full]") { solveMiplib("mas74", 600.0); }
TEST_CASE("miplib mas76", "[miplib-full]") { solveMiplib("mas76", 600.0); }
TEST_CASE("miplib modglob", "[miplib-full]") { solveMiplib("modglob", 600.0); }
TEST_CASE("miplib rout", "[miplib-full]") { solveMiplib("rout", 600.0); }
TEST_CASE("miplib qiu", "[miplib-full]") { solveMiplib("qiu", 600.0); }
TEST_CASE("miplib noswot", "[miplib-full]") { solveMiplib("noswot", 600.0); }
TEST_CASE("miplib harp2", "[miplib-full]") { solveMiplib("harp2", 600.0); }
TEST_CASE("miplib dsbmip", "[miplib-full]") { solveMiplib("dsbmip", 600.0); }
TEST_CASE("miplib danoint", "[miplib-full]") { solveMiplib("danoint", 600.0); }
TEST_CASE("miplib mod011", "[miplib-full]") { solveMiplib("mod011", 600.0); }
TEST_CASE("miplib rentacar", "[miplib-full]") { solveMiplib("rentacar", 600.0); }
