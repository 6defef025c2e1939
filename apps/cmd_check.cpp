// duet check PROBLEM SOLUTION: is the solution a valid plan for the problem?
// Independent of every solver: it reads both files and runs the plan checker
// (duet::check, duet/facade/io.h).
// Exit 0 valid, 1 invalid (every violation is printed with its rule and operation),
// 2 unreadable input.
#include <memory>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "commands.h"
#include "duet/duet.h"

namespace duet::app {
namespace {

struct CheckCommandOptions {
  std::string problem;
  std::string solution;
  bool json = false;
  bool brief = false;
};

std::string objectLabel(const core::Problem& p, int o) { return o == core::kIdle ? "idle" : p.objects[static_cast<std::size_t>(o)].name; }

// A readable table of the plan: one line per operation.
void printPlan(const core::Problem& p, const core::Solution& s, const std::string& problem_file,
               const std::string& solution_file) {
  auto plural = [](std::size_t n, const char* word) { return fmt::format("{} {}{}", n, word, n == 1 ? "" : "s"); };
  fmt::print("problem   {}: {} domain, {}, {}, arms '{}' and '{}', per_unit {}, pick_drop {}\n", problem_file,
             duet::toString(p.domain), plural(p.objects.size(), "object"),
             p.domain == core::Domain::kKuka ? plural(p.blocks.size(), "block") : plural(p.obstacles.size(), "obstacle"),
             p.arms[0].name,
             p.arms[1].name, p.cost.per_unit, p.cost.pick_drop);
  fmt::print("solution  {}: method '{}', {} space, status {}, {} operations, cost {}\n", solution_file, s.method,
             duet::toString(s.space), duet::toString(s.status), s.operations.size(),
             s.cost ? fmt::format("{:.6f}", *s.cost) : std::string("-"));
  if (s.operations.empty()) return;
  fmt::print("\n  {:>3}  {:<8}  {:<18}  {:<18}  {:>10}\n", "op", "kind", p.arms[0].name, p.arms[1].name, "cost");
  for (std::size_t i = 0; i < s.operations.size(); ++i) {
    const core::Operation& op = s.operations[i];
    std::string cell[core::kNumArms];
    for (int arm = 0; arm < core::kNumArms; ++arm) {
      const core::ArmMotion& m = op.arms[static_cast<std::size_t>(arm)];
      if (op.kind == core::OperationKind::kTransfer) {
        cell[arm] = m.object == core::kIdle ? "idle (at home)" : "carries " + objectLabel(p, m.object);
      } else {
        // Where the transit takes the arm: the next transfer's object, or home.
        std::string to = "home";
        if (i + 1 < s.operations.size() && s.operations[i + 1].kind == core::OperationKind::kTransfer) {
          const int o = s.operations[i + 1].arms[static_cast<std::size_t>(arm)].object;
          if (o != core::kIdle) to = objectLabel(p, o);
        }
        cell[arm] = "-> " + to;
      }
    }
    fmt::print("  {:>3}  {:<8}  {:<18}  {:<18}  {:>10.6f}\n", i, duet::toString(op.kind), cell[0], cell[1],
               op.cost);
  }
  fmt::print("\n");
}

int runCheck(const CheckCommandOptions& o) {
  const core::Problem problem = readProblem(o.problem);
  const core::Solution solution = readSolution(o.solution, problem);
  spdlog::info("read {} objects and {} operations", problem.numObjects(), solution.operations.size());
  const check::CheckReport report = duet::checkSolution(problem, solution);
  if (o.json) {
    nlohmann::ordered_json out;
    out["valid"] = report.valid();
    out["violations"] = nlohmann::ordered_json::array();
    for (const check::Violation& v : report.violations) {
      out["violations"].push_back({{"rule", v.rule}, {"operation", v.operation}, {"message", v.message}});
    }
    out["notes"] = report.notes;
    fmt::print("{}\n", out.dump());
    return report.valid() ? kExitOk : kExitNegative;
  }
  if (!o.brief) printPlan(problem, solution, o.problem, o.solution);
  for (const check::Violation& v : report.violations) {
    if (v.operation >= 0) {
      fmt::print("operation {}: [{}] {}\n", v.operation, v.rule, v.message);
    } else {
      fmt::print("plan: [{}] {}\n", v.rule, v.message);
    }
  }
  for (const std::string& note : report.notes) fmt::print("note: {}\n", note);
  if (report.valid()) {
    fmt::print("OK\n");
    return kExitOk;
  }
  fmt::print("INVALID: {} violation{}\n", report.violations.size(), report.violations.size() == 1 ? "" : "s");
  return kExitNegative;
}

}  // namespace

void addCheckCommand(CLI::App& app, Commands& commands) {
  auto opts = std::make_shared<CheckCommandOptions>();
  CLI::App* sub = app.add_subcommand("check", "Check a solution file against its problem file (exit 0 valid, 1 invalid, 2 bad input)");
  sub->add_option("problem", opts->problem, "Problem file (duet.problem/1)")->required();
  sub->add_option("solution", opts->solution, "Solution file (duet.solution/1)")->required();
  sub->add_flag("--json", opts->json, "Print one JSON object {valid, violations} instead of text");
  sub->add_flag("--brief", opts->brief, "Print only the verdict (and the violations), not the plan table");
  commands.add(sub, [opts] { return runCheck(*opts); });
}

}  // namespace duet::app
