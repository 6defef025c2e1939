"""duet.check: the independent plan checker."""
import pytest

import duet


def test_the_example_solution_is_valid_like_the_command_says(examples, cli):
    problem = duet.read_problem(examples / "picker-6.json")
    solution = duet.read_solution(examples / "picker-6.solution.json", problem)
    report = duet.check(problem, solution)
    expected = cli("check", examples / "picker-6.json", examples / "picker-6.solution.json", "--json")
    assert report.valid is expected["valid"] is True
    assert report.violations == [] and solution.status == "solved"
    assert solution.transfers == [(0, 1), (2, 3), (4, None), (None, 5)]


def test_a_moved_waypoint_is_a_violation_naming_rule_and_operation(examples, cli, tmp_path):
    problem = duet.read_problem(examples / "picker-6.json")
    solution = duet.read_solution(examples / "picker-6.solution.json", problem)
    arm = solution.operations[2].arms[0]
    path = arm.path
    path[-1, 1] += 0.05  # the left arm ends its transit beside object c
    arm.path = path
    report = duet.check(problem, solution)
    assert not report.valid
    rules = {(v.rule, v.operation) for v in report.violations}
    assert ("path-endpoints", 2) in rules
    assert all(v.message for v in report.violations)
    # The command gives the same verdict on the same file.
    out = tmp_path / "broken.json"
    duet.write_solution(out, solution, problem)
    expected = cli("check", examples / "picker-6.json", out, "--json")
    assert expected["valid"] is False
    assert {(v["rule"], v["operation"]) for v in expected["violations"]} == rules


def test_a_solution_of_another_problem_is_not_accepted(examples):
    six = duet.read_problem(examples / "picker-6.json")
    seven = duet.read_problem(examples / "picker-7-odd.json")
    solution = duet.solve(six).solution
    try:
        report = duet.check(seven, solution)
    except duet.InputError as err:  # refused by the solution reader: the objects differ
        assert str(err)
        return
    assert not report.valid
