// Netlib acceptance harness: every instance of ../shared/data/netlib/optima.tsv
// is solved through solveLp (presolve on, as `duet lp` does) and checked:
//   * status optimal and objective within rel 1e-6 of the manifest value
//     plus the model's objective constant (e226: -18.751929066 + 7.113 =
//     -11.638929066; see ../shared/data/README.md);
//   * certificates on the ORIGINAL model (lp_certificates.h): primal
//     feasibility, dual feasibility of the reduced costs and duals, and
//     complementary slackness, with primal = dual objective.
// Tags: [netlib] marks the CI subset (ctest label `netlib`: all but the four
// slowest, dfl001, pilot, greenbea and d2q06c, about 15 s), every instance is
// also [netlib-full] (ctest labels `netlib-full;full`, `make check-netlib`).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/shared_data.h"
#include "duet/milp/lp_solve.h"
#include "duet/milp/mps.h"
#include "lp_certificates.h"

using namespace duet::milp;

namespace {

void solveNetlib(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(DUET_DATA_DIR) / "netlib";
  if (!duet::testing::haveSharedData(dir / "optima.tsv")) return;
  double expected = std::nan("");
  {
    std::ifstream in(dir / "optima.tsv");
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ss(line);
      std::string n;
      int rows = 0, cols = 0;
      double v = 0.0;
      if (ss >> n >> rows >> cols >> v && n == name) expected = v;
    }
  }
  REQUIRE(!std::isnan(expected));
  const LpModel model = readMps(dir / (name + ".mps"));
  expected += model.offset;  // the manifest value is c^T x without the constant
  LpSolveOptions opt;
  opt.simplex.time_limit_s = 600.0;
  const LpSolveResult r = solveLp(model, opt);
  INFO(name << ": status " << duet::toString(r.lp.status) << ", objective " << r.lp.objective << ", expected "
            << expected << ", iterations " << r.lp.iterations << ", " << r.lp.time_s << " s");
  REQUIRE(r.lp.status == LpStatus::kOptimal);
  CHECK(std::fabs(r.lp.objective - expected) <= 1e-6 * std::max(1.0, std::fabs(expected)));
  const auto cert = testing::checkOptimal(model, r.lp);
  INFO("certificate: " << cert.why);
  CHECK(cert.ok);
}

}  // namespace

#define DUET_NETLIB(file, tags) \
  TEST_CASE("netlib " file, tags) { solveNetlib(file); }

DUET_NETLIB("25fv47", "[netlib-full][netlib]")
DUET_NETLIB("80bau3b", "[netlib-full][netlib]")
DUET_NETLIB("adlittle", "[netlib-full][netlib]")
DUET_NETLIB("afiro", "[netlib-full][netlib]")
DUET_NETLIB("agg", "[netlib-full][netlib]")
DUET_NETLIB("agg2", "[netlib-full][netlib]")
DUET_NETLIB("agg3", "[netlib-full][netlib]")
DUET_NETLIB("bandm", "[netlib-full][netlib]")
DUET_NETLIB("beaconfd", "[netlib-full][netlib]")
DUET_NETLIB("blend", "[netlib-full][netlib]")
DUET_NETLIB("bnl1", "[netlib-full][netlib]")
DUET_NETLIB("bnl2", "[netlib-full][netlib]")
DUET_NETLIB("boeing1", "[netlib-full][netlib]")
DUET_NETLIB("boeing2", "[netlib-full][netlib]")
DUET_NETLIB("bore3d", "[netlib-full][netlib]")
DUET_NETLIB("brandy", "[netlib-full][netlib]")
DUET_NETLIB("capri", "[netlib-full][netlib]")
DUET_NETLIB("cycle", "[netlib-full][netlib]")
DUET_NETLIB("czprob", "[netlib-full][netlib]")
DUET_NETLIB("d2q06c", "[netlib-full]")
DUET_NETLIB("d6cube", "[netlib-full][netlib]")
DUET_NETLIB("degen2", "[netlib-full][netlib]")
DUET_NETLIB("degen3", "[netlib-full][netlib]")
DUET_NETLIB("dfl001", "[netlib-full]")
DUET_NETLIB("e226", "[netlib-full][netlib]")
DUET_NETLIB("etamacro", "[netlib-full][netlib]")
DUET_NETLIB("fffff800", "[netlib-full][netlib]")
DUET_NETLIB("finnis", "[netlib-full][netlib]")
DUET_NETLIB("fit1d", "[netlib-full][netlib]")
DUET_NETLIB("fit1p", "[netlib-full][netlib]")
DUET_NETLIB("forplan", "[netlib-full][netlib]")
DUET_NETLIB("ganges", "[netlib-full][netlib]")
DUET_NETLIB("gfrd-pnc", "[netlib-full][netlib]")
DUET_NETLIB("greenbea", "[netlib-full]")
DUET_NETLIB("greenbeb", "[netlib-full][netlib]")
DUET_NETLIB("grow15", "[netlib-full][netlib]")
DUET_NETLIB("grow22", "[netlib-full][netlib]")
DUET_NETLIB("grow7", "[netlib-full][netlib]")
DUET_NETLIB("israel", "[netlib-full][netlib]")
DUET_NETLIB("kb2", "[netlib-full][netlib]")
DUET_NETLIB("lotfi", "[netlib-full][netlib]")
DUET_NETLIB("maros", "[netlib-full][netlib]")
DUET_NETLIB("modszk1", "[netlib-full][netlib]")
DUET_NETLIB("nesm", "[netlib-full][netlib]")
DUET_NETLIB("perold", "[netlib-full][netlib]")
DUET_NETLIB("pilot", "[netlib-full]")
DUET_NETLIB("pilot4", "[netlib-full][netlib]")
DUET_NETLIB("pilotja", "[netlib-full][netlib]")
DUET_NETLIB("pilotnov", "[netlib-full][netlib]")
DUET_NETLIB("pilotwe", "[netlib-full][netlib]")
DUET_NETLIB("recipe", "[netlib-full][netlib]")
DUET_NETLIB("sc105", "[netlib-full][netlib]")
DUET_NETLIB("sc205", "[netlib-full][netlib]")
DUET_NETLIB("sc50a", "[netlib-full][netlib]")
DUET_NETLIB("sc50b", "[netlib-full][netlib]")
DUET_NETLIB("scagr25", "[netlib-full][netlib]")
DUET_NETLIB("scagr7", "[netlib-full][netlib]")
DUET_NETLIB("scfxm1", "[netlib-full][netlib]")
DUET_NETLIB("scfxm2", "[netlib-full][netlib]")
DUET_NETLIB("scfxm3", "[netlib-full][netlib]")
DUET_NETLIB("scorpion", "[netlib-full][netlib]")
DUET_NETLIB("scrs8", "[netlib-full][netlib]")
DUET_NETLIB("scsd1", "[netlib-full][netlib]")
DUET_NETLIB("scsd6", "[netlib-full][netlib]")
DUET_NETLIB("scsd8", "[netlib-full][netlib]")
DUET_NETLIB("sctap1", "[netlib-full][netlib]")
DUET_NETLIB("sctap2", "[netlib-full][netlib]")
DUET_NETLIB("sctap3", "[netlib-full][netlib]")
DUET_NETLIB("seba", "[netlib-full][netlib]")
DUET_NETLIB("share1b", "[netlib-full][netlib]")
DUET_NETLIB("share2b", "[netlib-full][netlib]")
DUET_NETLIB("shell", "[netlib-full][netlib]")
DUET_NETLIB("ship04l", "[netlib-full][netlib]")
DUET_NETLIB("ship04s", "[netlib-full][netlib]")
DUET_NETLIB("ship08l", "[netlib-full][netlib]")
DUET_NETLIB("ship08s", "[netlib-full][netlib]")
DUET_NETLIB("ship12l", "[netlib-full][netlib]")
DUET_NETLIB("ship12s", "[netlib-full][netlib]")
DUET_NETLIB("sierra", "[netlib-full][netlib]")
DUET_NETLIB("stair", "[netlib-full][netlib]")
DUET_NETLIB("standata", "[netlib-full][netlib]")
DUET_NETLIB("standgub", "[netlib-full][netlib]")
DUET_NETLIB("standmps", "[netlib-full][netlib]")
DUET_NETLIB("stocfor1", "[netlib-full][netlib]")
DUET_NETLIB("stocfor2", "[netlib-full][netlib]")
DUET_NETLIB("tuff", "[netlib-full][netlib]")
DUET_NETLIB("vtpbase", "[netlib-full][netlib]")
DUET_NETLIB("woodw", "[netlib-full][netlib]")
