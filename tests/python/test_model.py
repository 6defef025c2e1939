"""The problem model in Python: built in code, read, written, generated, validated."""
import json

import numpy as np
import pytest

import duet


def six_in_code():
    """examples/picker-6.json built field by field."""
    return duet.Problem(
        domain="picker",
        table=((0, 0), (1, 1)),
        arms=[duet.Arm("left", home=(-0.1, 0.5), radius=0.02), duet.Arm("right", home=(1.1, 0.5), radius=0.02)],
        objects=[
            duet.Object(name, start, goal, radius=0.02)
            for name, start, goal in [
                ("a", (0.1, 0.2), (0.3, 0.3)),
                ("b", (0.9, 0.2), (0.7, 0.3)),
                ("c", (0.1, 0.8), (0.3, 0.7)),
                ("d", (0.9, 0.8), (0.7, 0.7)),
                ("e", (0.2, 0.5), (0.35, 0.9)),
                ("f", (0.8, 0.5), (0.65, 0.1)),
            ]
        ],
        obstacles=[duet.Obstacle([[0.45, 0.4], [0.55, 0.4], [0.55, 0.6], [0.45, 0.6]])],
        cost=duet.Costs(per_unit=1.0, pick_drop=0.05),
    )


def test_a_problem_built_in_code_equals_the_file(examples):
    read = duet.read_problem(examples / "picker-6.json")
    built = six_in_code()
    assert built.to_json() == read.to_json()
    assert duet.solve(built, method="tom").cost == duet.solve(read, method="tom").cost


def test_fields_read_and_write_through(examples):
    p = duet.read_problem(examples / "picker-6.json")
    assert p.domain == "picker" and p.num_objects == 6 and len(p.arms) == 2
    assert p.objects[0].name == "a" and (p.objects[0].start.x, p.objects[0].start.y) == (0.1, 0.2)
    assert p.object_index("c") == 2 and p.object_index("zz") == -1
    assert p.obstacles[0].polygon.shape == (4, 2)
    assert p.table.min == (0.0, 0.0) and p.table.max == (1.0, 1.0)
    # Lists and nested poses have reference semantics.
    p.objects[0].goal.y = 0.25
    p.objects[1].radius = 0.03
    p.cost.pick_drop = 0.1
    doc = json.loads(p.to_json())
    assert doc["objects"][0]["goal"][1] == 0.25
    assert doc["objects"][1]["radius"] == 0.03
    assert doc["cost"]["pick_drop"] == 0.1
    del p.objects[5]
    p.objects.append(duet.Object("g", (0.8, 0.6), (0.6, 0.2), radius=0.02))
    assert [o.name for o in p.objects][-1] == "g"
    assert p.validated().num_objects == 6


def test_write_and_read_back(examples, tmp_path):
    p = six_in_code()
    out = tmp_path / "p.json"
    duet.write_problem(out, p)
    assert duet.read_problem(out).to_json() == p.to_json()
    assert duet.problem_from_json(out.read_text()).to_json() == p.to_json()


def test_generators_equal_the_command(cli, tmp_path):
    out = tmp_path / "g.json"
    cli("generate", "picker", "--objects", 9, "--seed", 4, "--obstacles", 2, "--pick-drop", 0.1, "--out", out)
    mine = duet.generate_picker(objects=9, seed=4, obstacles=2, pick_drop=0.1)
    assert mine.to_json() == duet.read_problem(out).to_json()
    assert mine.to_json() != duet.generate_picker(objects=9, seed=5, obstacles=2, pick_drop=0.1).to_json()
    out = tmp_path / "k.json"
    cli("generate", "kuka", "--objects", 3, "--seed", 2, "--out", out)
    kuka = duet.generate_kuka(objects=3, seed=2)
    assert kuka.domain == "kuka" and len(kuka.arms[0].home_joints) == 7
    assert kuka.to_json() == duet.read_problem(out).to_json()


def test_an_invalid_problem_in_code_is_refused_with_its_field():
    p = six_in_code()
    p.objects[3].radius = -0.01
    with pytest.raises(duet.InputError) as err:
        duet.solve(p)
    assert err.value.pointer == "/objects/3/radius" and err.value.value == "-0.01"
    assert "/objects/3/radius" in str(err.value)
    p = six_in_code()
    p.objects[1].start = (0.1, 0.2)  # on top of object a: not monotone
    with pytest.raises(duet.InputError, match="/objects/1"):
        p.validated()
    p = six_in_code()
    del p.arms[1]
    with pytest.raises(duet.InputError, match="/arms"):
        duet.solve(p)


def test_poses_and_boxes_accept_sequences():
    arm = duet.Arm("l", home=duet.Pose(1, 2, yaw=0.5), radius=0.1, reach=((0, 0), (0.6, 1)))
    assert arm.home.yaw == 0.5 and arm.reach.max == (0.6, 1.0)
    arm.reach = None
    assert arm.reach is None
    with pytest.raises(ValueError):
        duet.Object("o", (1,), (0, 0))
    obs = duet.Obstacle(np.array([[0, 0], [1, 0], [0, 1]]))
    assert obs.polygon.tolist() == [[0, 0], [1, 0], [0, 1]]
