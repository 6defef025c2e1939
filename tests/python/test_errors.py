"""Bad input raises duet.Error (duet.InputError) with the reader's message and fields."""
import json

import pytest

import duet


def test_the_hierarchy():
    assert issubclass(duet.InputError, duet.Error) and issubclass(duet.InputError, ValueError)
    assert issubclass(duet.InternalError, duet.Error) and issubclass(duet.Error, Exception)


def test_a_bad_field_names_file_pointer_and_value(examples, tmp_path, cli):
    doc = json.loads((examples / "picker-6.json").read_text())
    doc["objects"][3]["radius"] = -0.01
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(doc))
    with pytest.raises(duet.Error) as err:
        duet.read_problem(bad)
    e = err.value
    assert isinstance(e, duet.InputError)
    assert e.file == str(bad) and e.pointer == "/objects/3/radius" and e.value == "-0.01"
    assert "negative radius" in e.reason
    assert str(e) == f"{bad}: /objects/3/radius: {e.reason} (value -0.01)"
    # The command prints the same message.
    done = cli("solve", bad, check=False)
    assert done.returncode == 2 and str(e) in done.stderr


def test_malformed_json_and_missing_files(tmp_path):
    bad = tmp_path / "broken.json"
    bad.write_text('{"format": "duet.problem/1", ')
    with pytest.raises(duet.InputError) as err:
        duet.read_problem(bad)
    assert err.value.file == str(bad) and str(bad) in str(err.value)
    with pytest.raises(duet.InputError, match="cannot open"):
        duet.read_problem(tmp_path / "absent.json")


def test_bad_requests(examples):
    p = duet.read_problem(examples / "picker-6.json")
    with pytest.raises(duet.InputError, match="nosuch"):
        duet.solve(p, method="nosuch")
    with pytest.raises(duet.InputError):
        duet.solve(p, planner="nosuch")
    with pytest.raises(duet.InputError):
        duet.solve(p, time_limit=-1.0)
    with pytest.raises(duet.InputError, match="space"):
        duet.solve(p, space="diagonal")
    with pytest.raises(duet.InputError, match="exhaustive|14"):
        duet.solve(duet.read_problem(examples / "picker-24.json"), method="exhaustive")


def test_engine_input_errors(tmp_path):
    mps = tmp_path / "bad.mps"
    mps.write_text("NAME bad\nROWS\n N obj\n L c1\nCOLUMNS\n x obj 1 c9 2\nENDATA\n")
    with pytest.raises(duet.InputError, match="bad.mps:6"):
        duet.read_mps(mps)
    with pytest.raises(duet.InputError, match="columns"):
        duet.LpModel(c=[1, 2, 3], A=[[1, 2]])
    with pytest.raises(duet.InputError):
        duet.LpModel(c=[1], A=[[1]], col_lower=[2], col_upper=[1])
    with pytest.raises(ValueError):
        duet.tsp([[0, 1, 2]])
