// A small Netlib subset solved by the dual simplex: objective against the
// published optimum (../shared/data/netlib/optima.tsv) and a full KKT
// certificate of the returned point. The complete 88-instance harness is
// separate (label `full`).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../support/shared_data.h"
#include "duet/milp/dual_simplex.h"
#include "duet/milp/mps.h"
#include "lp_certificates.h"

using namespace duet::milp;

namespace {
std::map<std::string, double> netlibOptima(const std::filesystem::path& dir) {
  std::map<std::string, double> opt;
  std::ifstream f(dir / "optima.tsv");
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    std::istringstream is(line);
    std::string name;
    int rows = 0, cols = 0;
    double value = 0.0;
    if (is >> name >> rows >> cols >> value) opt[name] = value;
  }
  // e226: the manifest value plus the objective constant (data/README.md)
  opt["e226"] = -11.638929066;
  return opt;
}
}  // namespace

TEST_CASE("DualSimplex: Netlib subset reaches the published optima", "[milp][simplex][netlib-subset]") {
  const std::filesystem::path dir = std::filesystem::path(DUET_DATA_DIR) / "netlib";
  if (!duet::testing::haveSharedData(dir / "optima.tsv")) return;
  const auto optima = netlibOptima(dir);
  const char* names[] = {"afiro",    "sc50a",    "adlittle", "blend",  "kb2",   "share2b",
                         "stocfor1", "boeing2",  "israel",   "bore3d", "e226",  "grow7",
                         "finnis",   "etamacro", "degen2",   "perold", "pilot4"};
  for (const char* name : names) {
    INFO("instance " << name);
    const LpModel lp = readMps(dir / (std::string(name) + ".mps"));
    DualSimplex s;
    s.load(lp);
    const LpResult r = s.solve();
    REQUIRE(r.status == LpStatus::kOptimal);
    const double ref = optima.at(name);
    CHECK(std::abs(r.objective - ref) <= 1e-6 * std::max(1.0, std::abs(ref)));
    auto c = testing::checkOptimal(lp, r, 1e-6);
    INFO(c.why);
    CHECK(c.ok);
  }
}
