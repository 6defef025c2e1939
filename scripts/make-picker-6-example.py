#!/usr/bin/env python3
"""Writes examples/picker-6.json and the hand-made plan examples/picker-6.solution.json.

The plan is chosen by hand (general space: two paired transfers, then one transfer
per arm with the other arm idle at home); paths are straight lines at 1 m/s with one
detour and one wait. Costs are computed here, independently of duet's C++ code
(paper Eq. 4: per operation the max over arms of per_unit * arc length + pick_drop
per object carried, summed over all operations including the home moves).
Run from the repository root: python3 scripts/make-picker-6-example.py
"""
import json
import math

PER_UNIT, PICK_DROP = 1.0, 0.05
HOME = [(-0.1, 0.5), (1.1, 0.5)]
objects = {  # name: (start, goal)
    "a": ((0.1, 0.2), (0.3, 0.3)), "b": ((0.9, 0.2), (0.7, 0.3)),
    "c": ((0.1, 0.8), (0.3, 0.7)), "d": ((0.9, 0.8), (0.7, 0.7)),
    "e": ((0.2, 0.5), (0.35, 0.9)), "f": ((0.8, 0.5), (0.65, 0.1)),
}
problem = {
    "format": "duet.problem/1",
    "comment": "Hand-made example: six objects, one obstacle in the middle, pick/drop cost.",
    "domain": "picker",
    "table": {"min": [0, 0], "max": [1, 1]},
    "arms": [{"name": "left", "home": list(HOME[0]), "radius": 0.02},
             {"name": "right", "home": list(HOME[1]), "radius": 0.02}],
    "objects": [{"name": n, "start": list(s), "goal": list(g), "radius": 0.02} for n, (s, g) in objects.items()],
    "obstacles": [{"polygon": [[0.45, 0.4], [0.55, 0.4], [0.55, 0.6], [0.45, 0.6]]}],
    "cost": {"per_unit": PER_UNIT, "pick_drop": PICK_DROP},
}


def path(*points, wait_first=0.0):
    """Timed waypoints at 1 m/s; optionally wait `wait_first` seconds at the first point."""
    t, out = 0.0, [[0.0, *points[0]]]
    if wait_first > 0:
        t = wait_first
        out.append([t, *points[0]])
    for p, q in zip(points, points[1:]):
        t += math.dist(p, q)
        out.append([t, *q])
    return out


def length(p):
    return sum(math.dist(a[1:], b[1:]) for a, b in zip(p, p[1:]))


S = {n: s for n, (s, g) in objects.items()}
G = {n: g for n, (s, g) in objects.items()}
ops = [  # (kind, [(object or None, path) for left, right])
    ("transit", [(None, path(HOME[0], S["a"])), (None, path(HOME[1], S["b"]))]),
    ("transfer", [("a", path(S["a"], G["a"])), ("b", path(S["b"], G["b"], wait_first=0.05))]),
    ("transit", [(None, path(G["a"], (0.2, 0.55), S["c"])), (None, path(G["b"], S["d"]))]),
    ("transfer", [("c", path(S["c"], G["c"])), ("d", path(S["d"], G["d"]))]),
    ("transit", [(None, path(G["c"], S["e"])), (None, path(G["d"], HOME[1]))]),
    ("transfer", [("e", path(S["e"], G["e"])), (None, path(HOME[1]))]),
    ("transit", [(None, path(G["e"], HOME[0])), (None, path(HOME[1], S["f"]))]),
    ("transfer", [(None, path(HOME[0])), ("f", path(S["f"], G["f"]))]),
    ("transit", [(None, path(HOME[0])), (None, path(G["f"], HOME[1]))]),
]
operations, total = [], 0.0
for kind, arms in ops:
    cost = max(PER_UNIT * length(p) + (PICK_DROP if obj else 0.0) for obj, p in arms)
    total += cost
    operations.append({"kind": kind, "cost": cost,
                       "arms": [({"object": obj, "path": p} if kind == "transfer" else {"path": p}) for obj, p in arms]})
solution = {"format": "duet.solution/1", "comment": "Hand-made plan (scripts/make-picker-6-example.py).",
            "method": "hand", "space": "general", "status": "solved", "cost": total,
            "operations": operations, "stats": {"time_s": 0}}


def dump(doc):
    """One arm motion per line: readable and diff-friendly."""
    lines = ["{"]
    for key, value in doc.items():
        if key != "operations":
            lines.append(f"  {json.dumps(key)}: {json.dumps(value)},")
            continue
        lines.append('  "operations": [')
        for i, op in enumerate(value):
            arms = ",\n".join("      " + json.dumps(a) for a in op["arms"])
            sep = "," if i + 1 < len(value) else ""
            lines.append(f'    {{"kind": {json.dumps(op["kind"])}, "cost": {json.dumps(op["cost"])}, "arms": [\n{arms}]}}{sep}')
        lines.append("  ],")
    lines[-1] = lines[-1].rstrip(",")
    return "\n".join(lines) + "\n}\n"


with open("examples/picker-6.json", "w") as f:
    f.write(json.dumps(problem, indent=1) + "\n")
with open("examples/picker-6.solution.json", "w") as f:
    f.write(dump(solution))
print(f"total cost {total:.12f}")
