"""duet.solve / duet.compare against the command (`duet solve --json`, `duet compare`)."""
import numpy as np
import pytest

import duet

# Every bundled picker problem with TOM and the exact method, plus the Kuka example
# (its default planner, dRRT*, is seeded and deterministic). dRRT* queries stop at a
# wall-clock budget, so both sides get a budget that no query reaches: otherwise a
# loaded machine could end a query differently in the two runs.
CASES = [
    ("picker-6.json", "tom", False),
    ("picker-6.json", "exhaustive", False),
    ("picker-6.json", "tom", True),
    ("picker-7-odd.json", "tom", False),
    ("picker-10-split-reach.json", "tom", False),
    ("picker-10-polygons.json", "tom", True),
    ("picker-12-obstacles.json", "tom", False),
    ("picker-24.json", "tom", False),
    ("kuka-4.json", "tom", False),
]


@pytest.mark.parametrize("name,method,lazy", CASES)
def test_solve_equals_the_command(examples, cli, name, method, lazy):
    args = ["solve", examples / name, "--method", method, "--json", "--query-time", "120"]
    expected = cli(*(args + (["--lazy"] if lazy else [])))
    result = duet.solve(duet.read_problem(examples / name), method=method, lazy=lazy, query_time=120.0)
    assert result.status == expected["status"]
    assert result.method == expected["method"]
    assert result.evaluation == expected["evaluation"]
    assert result.space == expected["space"]
    assert result.planner == expected["planner"]
    if expected["cost"] is None:
        assert result.cost is None
    else:
        assert result.cost == pytest.approx(expected["cost"], rel=1e-12, abs=1e-12)
    assert result.queries == expected["planner_queries"]
    assert result.failed_queries == expected["failed_queries"]
    assert result.rounds == expected["rounds"]
    assert result.tour_optimal == expected["tour_optimal"]
    assert len(result.transfers) == expected["transfers"]
    assert result.time_s >= result.planning_time_s >= 0.0
    if result.has_plan:
        assert result.checked and result.check.valid and result.valid


def test_the_solution_holds_the_plan_and_numpy_paths(examples):
    problem = duet.read_problem(examples / "picker-6.json")
    result = duet.solve(problem, method="exhaustive")
    sol = result.solution
    assert sol.status == "solved" and sol.cost == pytest.approx(result.cost)
    assert sol.transfers == result.transfers
    ops = sol.operations
    assert len(ops) == 2 * len(result.transfers) + 1
    assert [op.kind for op in ops] == ["transit", "transfer"] * len(result.transfers) + ["transit"]
    moved = sorted(o for left, right in result.transfers for o in (left, right) if o is not None)
    assert moved == list(range(problem.num_objects))
    for i, op in enumerate(ops):
        for k, arm in enumerate(op.arms):
            path = arm.path
            assert isinstance(path, np.ndarray) and path.ndim == 2 and path.shape[1] == 3  # t, x, y
            assert path[0, 0] == 0.0 and np.all(np.diff(path[:, 0]) >= 0.0)
            if op.kind == "transfer":
                assert arm.object == result.transfers[i // 2][k]
    # The first transit starts at the homes, the last one ends there.
    for k, arm in enumerate(problem.arms):
        assert tuple(ops[0].arms[k].path[0, 1:]) == pytest.approx((arm.home.x, arm.home.y))
        assert tuple(ops[-1].arms[k].path[-1, 1:]) == pytest.approx((arm.home.x, arm.home.y))
    assert sum(op.cost for op in ops) == pytest.approx(result.cost, rel=1e-9)


def test_a_written_solution_passes_the_command_checker(examples, cli, tmp_path):
    problem = duet.read_problem(examples / "picker-10-polygons.json")
    result = duet.solve(problem, method="tom", lazy=True)
    out = tmp_path / "plan.json"
    duet.write_solution(out, result.solution, problem)
    verdict = cli("check", examples / "picker-10-polygons.json", out, "--json")
    assert verdict["valid"] is True
    again = duet.read_solution(out, problem)
    assert again.cost == pytest.approx(result.cost, rel=1e-12)
    assert again.transfers == result.transfers


def test_solve_accepts_a_path_and_the_options(examples):
    paired = duet.solve(str(examples / "picker-6.json"), "tom", space="paired", planner="straight", time_limit=None)
    assert paired.space == "paired" and paired.planner == "straight"
    rnd = [duet.solve(examples / "picker-6.json", "random", seed=s).cost for s in (1, 1, 2)]
    assert rnd[0] == rnd[1]


def test_paper_tom_equals_the_command_and_is_never_cheaper(examples, cli):
    # picker-24: the orientations chosen with the tour give a cheaper plan than the paper's.
    p = duet.read_problem(examples / "picker-24.json")
    paper = duet.solve(p, "tom", paper_tom=True)
    expected = cli("solve", examples / "picker-24.json", "--paper-tom", "--json")
    assert paper.cost == pytest.approx(expected["cost"], rel=1e-12)
    assert paper.queries == expected["planner_queries"]
    oriented = duet.solve(p, "tom")
    assert oriented.cost < paper.cost
    rows = duet.compare(p, methods=["tom"], paper_tom=True).rows
    assert rows[0].cost == pytest.approx(paper.cost, rel=1e-12)


def test_solve_takes_the_drrt_budget_and_mode(examples, cli):
    # An iteration budget and the mode reach dRRT* (drrt-only: every motion by dRRT*):
    # both modes certify the roadmap optimum, so they agree, and the command agrees.
    p = examples / "picker-6.json"
    runs = {m: duet.solve(p, "tom", planner="drrt-only", query_iterations=30000, drrt_mode=m) for m in ("paper", "sweep")}
    assert runs["paper"].status == "solved" and runs["paper"].cost == pytest.approx(runs["sweep"].cost, rel=1e-9)
    out = cli("solve", str(p), "--method", "tom", "--planner", "drrt-only", "--query-iterations", "30000", "--json")
    assert out["cost"] == pytest.approx(runs["paper"].cost, rel=1e-12)
    with pytest.raises(duet.InputError):
        duet.solve(p, "tom", planner="drrt-only", drrt_mode="nope")
    with pytest.raises(duet.InputError):
        duet.solve(p, "tom", planner="drrt-only", query_iterations=0)


def test_compare_equals_the_command(examples, cli, tmp_path):
    csv = tmp_path / "rows.csv"
    cli("compare", examples / "picker-6.json", "--methods", "tom,exhaustive,lazy-tom", "--csv", csv)
    header, *lines = [line for line in csv.read_text().splitlines() if not line.startswith("#")]
    cols = header.split(",")
    expected = {row[cols.index("method")]: row for row in (line.split(",") for line in lines)}
    report = duet.compare(examples / "picker-6.json", ["tom", "exhaustive", "lazy-tom"])
    assert [r.method for r in report.rows] == ["tom", "exhaustive", "lazy-tom"]
    for row in report:
        exp = expected[row.method]
        assert row.status == exp[cols.index("status")]
        assert row.cost == pytest.approx(float(exp[cols.index("cost")]), rel=1e-9)
        assert row.check == "ok"
    assert report.best_cost == pytest.approx(report["exhaustive"].cost)
    assert report["tom"].ratio == pytest.approx(report["tom"].cost / report.best_cost)
    assert not report.interrupted


def test_registry_lists_methods_and_planners():
    names = [m["name"] for m in duet.methods()]
    assert {"tom", "milp", "exhaustive", "random", "single"} <= set(names)
    assert "drrt" in [p["name"] for p in duet.planners()]


def test_solves_run_in_threads_with_the_gil_released(examples):
    import threading
    import time

    problem = duet.read_problem(examples / "picker-12-obstacles.json")
    alone = duet.solve(problem, method="tom", lazy=True)
    results, ticks = [], []

    def work():
        results.append(duet.solve(problem, method="tom", lazy=True))

    threads = [threading.Thread(target=work) for _ in range(2)]
    for t in threads:
        t.start()
    while any(t.is_alive() for t in threads):  # Python keeps running while both solve
        ticks.append(time.monotonic())
        time.sleep(0.001)
    for t in threads:
        t.join()
    assert [r.cost for r in results] == [alone.cost, alone.cost]
    assert [r.queries for r in results] == [alone.queries, alone.queries]
    if alone.time_s > 0.05:
        assert len(ticks) >= 5
