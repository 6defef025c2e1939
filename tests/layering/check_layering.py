#!/usr/bin/env python3
"""The layering rules of DESIGN section 2, checked on the build and the sources.

Two checks:

* link graph: the file written at configure time (tests/layering/CMakeLists.txt) lists
  every target of the build with its LINK_LIBRARIES. Every duet target named below may
  reach, through the links (transitively), only what its rule allows;
* includes: a file under folder F may include "duet/X/..." only when X is F's own
  include directory or belongs to a target F's rule allows.

A rule lists the targets a target sits on directly; it may use those and, transitively,
what they may use (a target in DIRECT_ONLY may link only what its rule names). To add a
layer, add its target to USES and its folder to FOLDERS (the include directory is found
as FOLDER/include/duet/NAME). A rule that names a target absent from the build (the
facade before it exists) stands for what that target may use.

Usage: check_layering.py --graph FILE --source DIR   (exit 1 with a list of violations)
       check_layering.py --self-test                 (the checks find planted violations)
"""
import argparse
import os
import re
import sys

# Libraries: what each one sits on directly (DESIGN section 2).
USES = {
    "duet_base": [],
    "duet_milp": ["duet_base"],
    "duet_geometry": ["duet_base"],
    "duet_core": ["duet_milp"],
    "duet_scene": ["duet_core", "duet_geometry"],
    "duet_check": ["duet_scene"],
    "duet_planners": ["duet_scene"],
    "duet_facade": ["duet_check", "duet_planners"],
}

# Executables held to a rule (other programs and the tests are not).
EXECUTABLES = {
    "duet": ["duet_facade"],     # apps/: the command line sits on the facade
    "core_tests": ["duet_core"],  # core's own tests: no geometry, scene or checker
    "pyduet": ["duet_facade"],    # python/: the Python module binds the facade (and the engine below it)
}

# Targets that must link only what their rule names, not what lies below it (checked
# once every target the rule names is built).
DIRECT_ONLY = {"duet"}

# Pairs that must never be connected, in either direction where listed twice. They
# follow from USES; they are spelled out so that a wrong edit of USES is caught too.
FORBIDDEN = [
    ("duet_check", "duet_planners"),
    ("duet_planners", "duet_check"),
    ("duet_core", "duet_geometry"),
    ("duet_core", "duet_scene"),
    ("duet_geometry", "duet_core"),
    ("duet_scene", "duet_check"),
    ("duet_scene", "duet_planners"),
]

# Library folders of the source tree and their targets.
FOLDERS = {
    "base": "duet_base",
    "milp": "duet_milp",
    "geometry": "duet_geometry",
    "core": "duet_core",
    "scene": "duet_scene",
    "check": "duet_check",
    "planners": "duet_planners",
    "duet": "duet_facade",
}


def allowed(rules, target, built):
    """Targets `target` may reach: the closure of its rule; absent targets stand for their own rule."""
    seen = set()
    stack = list(rules.get(target, []))
    while stack:
        t = stack.pop()
        if t in seen:
            continue
        seen.add(t)
        stack.extend(USES.get(t, []))
    return {t for t in seen if t in built} if built is not None else seen


def read_graph(path):
    """{target: (type, [direct duet dependencies])} from the configure-time file."""
    graph = {}
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if not line:
                continue
            name, kind, deps = line.split("|", 2)
            out = []
            for d in deps.split(";"):
                d = re.sub(r"^\$<LINK_ONLY:(.*)>$", r"\1", d.strip())
                if d and not d.startswith("$<"):
                    out.append(d)
            graph[name] = (kind, out)
    return graph


def fold_parts(graph):
    """Object libraries named LIB_part are parts of LIB: their links count as LIB's."""
    owner = {}
    for name, (kind, _) in graph.items():
        owner[name] = name
        if kind == "OBJECT_LIBRARY":
            for lib in USES:
                if name.startswith(lib + "_"):
                    owner[name] = lib
    folded = {}
    for name, (kind, deps) in graph.items():
        o = owner[name]
        k, acc = folded.setdefault(o, (graph[o][0] if o in graph else kind, []))
        acc.extend(owner.get(d, d) for d in deps if owner.get(d, d) != o)
    return folded


def reach(graph, start):
    seen, stack = set(), list(graph.get(start, ("", []))[1])
    while stack:
        t = stack.pop()
        if t in seen or t not in graph:
            continue
        seen.add(t)
        stack.extend(graph[t][1])
    return seen


def check_graph(raw):
    errors = []
    graph = fold_parts(raw)
    built = set(graph)
    for a, b in FORBIDDEN:
        if b in allowed(USES, a, None):
            errors.append(f"rules: USES lets {a} reach {b}, which is forbidden")
    for name, (kind, _) in sorted(graph.items()):
        if name.startswith("duet_") and kind.endswith("_LIBRARY") and name not in USES:
            errors.append(f"{name}: a duet library without a rule (add it to USES in {os.path.basename(__file__)})")
    rules = dict(USES)
    rules.update(EXECUTABLES)
    for target in sorted(rules):
        if target not in graph:
            continue
        ok = allowed(rules, target, built)
        for dep in sorted(reach(graph, target)):
            if dep in rules and dep not in ok:
                errors.append(f"{target} reaches {dep}: allowed are {sorted(ok) or 'none'}")
        if target in DIRECT_ONLY and all(t in built for t in rules[target]):
            for dep in sorted(set(graph[target][1])):
                if dep in rules and dep not in rules[target]:
                    errors.append(f"{target} links {dep} directly: it may link only {rules[target]}")
    for a, b in FORBIDDEN:
        if a in graph and b in reach(graph, a):
            errors.append(f"{a} reaches {b} (forbidden)")
    return errors


INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]duet/([A-Za-z0-9_]+)/')


def include_dirs(source):
    """{include directory name: folder} from FOLDER/include/duet/NAME."""
    out = {}
    for folder in FOLDERS:
        d = os.path.join(source, folder, "include", "duet")
        if os.path.isdir(d):
            for name in os.listdir(d):
                if os.path.isdir(os.path.join(d, name)):
                    out[name] = folder
    return out


def check_includes(source, files_of=None):
    errors = []
    dirs = include_dirs(source)
    for folder, target in FOLDERS.items():
        root = os.path.join(source, folder)
        if not os.path.isdir(root):
            continue
        ok = allowed(USES, target, None) | {target}
        files = files_of(root) if files_of else walk(root)
        for path in files:
            with open(path, encoding="utf-8", errors="replace") as f:
                for n, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m or m.group(1) not in dirs:
                        continue
                    used = FOLDERS[dirs[m.group(1)]]
                    if used not in ok:
                        rel = os.path.relpath(path, source)
                        errors.append(f'{rel}:{n}: includes "duet/{m.group(1)}/" ({used}), not allowed for {target}')
    return errors


def walk(root):
    for d, _, names in os.walk(root):
        for name in names:
            if name.endswith((".h", ".hpp", ".cpp", ".cc")):
                yield os.path.join(d, name)


def self_test():
    """The checks report planted violations (and accept the same graph without them)."""
    import tempfile

    good = {
        "duet_base": ("STATIC_LIBRARY", []),
        "duet_milp": ("STATIC_LIBRARY", ["duet_base"]),
        "duet_geometry": ("STATIC_LIBRARY", ["duet_base", "duet_geometry_bullet"]),
        "duet_geometry_bullet": ("OBJECT_LIBRARY", ["duet_base", "Eigen3::Eigen"]),
        "duet_core": ("STATIC_LIBRARY", ["duet_milp", "$<LINK_ONLY:LEMON::lemon>"]),
        "duet_scene": ("STATIC_LIBRARY", ["duet_core", "duet_geometry"]),
        "duet_check": ("STATIC_LIBRARY", ["duet_core", "duet_scene"]),
        "duet_planners": ("STATIC_LIBRARY", ["duet_core", "duet_geometry", "duet_scene"]),
        "duet": ("EXECUTABLE", ["duet_check", "duet_planners"]),  # no facade built: allowed
        "core_tests": ("EXECUTABLE", ["duet_core"]),
    }
    failures = []
    if check_graph(good):
        failures.append(f"a valid graph was refused: {check_graph(good)}")
    plants = [
        ("duet_planners", "duet_check", "duet_planners reaches duet_check"),
        ("duet_check", "duet_planners", "duet_check reaches duet_planners"),
        ("duet_core", "duet_geometry", "duet_core reaches duet_geometry"),
        ("duet_geometry_bullet", "duet_core", "duet_geometry reaches duet_core"),
        ("core_tests", "duet_check", "core_tests reaches duet_check"),
        ("duet_scene", "duet_planners", "duet_scene reaches duet_planners"),
    ]
    for src, dst, expect in plants:
        bad = {k: (t, list(d)) for k, (t, d) in good.items()}
        bad[src][1].append(dst)
        if not any(expect in e for e in check_graph(bad)):
            failures.append(f"planted edge {src} -> {dst} not reported")
    with_facade = dict(good)
    with_facade["duet_facade"] = ("STATIC_LIBRARY", ["duet_check", "duet_planners"])
    with_facade["duet"] = ("EXECUTABLE", ["duet_facade"])
    if check_graph(with_facade):
        failures.append(f"a valid graph with a facade was refused: {check_graph(with_facade)}")
    with_facade["duet"] = ("EXECUTABLE", ["duet_facade", "duet_check"])
    if not any("duet links duet_check directly" in e for e in check_graph(with_facade)):
        failures.append("with a facade built, the command linking a library directly was not reported")
    unknown = dict(good)
    unknown["duet_extra"] = ("STATIC_LIBRARY", [])
    if not any("duet_extra" in e for e in check_graph(unknown)):
        failures.append("a duet library without a rule was not reported")
    with tempfile.TemporaryDirectory() as tmp:
        for folder in ("check", "planners"):
            os.makedirs(os.path.join(tmp, folder, "include", "duet", folder))
            os.makedirs(os.path.join(tmp, folder, "src"))
        with open(os.path.join(tmp, "planners", "src", "a.cpp"), "w") as f:
            f.write('#include "duet/planners/x.h"\n#include "duet/check/plan_checker.h"\n')
        with open(os.path.join(tmp, "check", "src", "b.cpp"), "w") as f:
            f.write('#include "duet/check/plan_checker.h"\n#  include <duet/planners/drrt.h>\n')
        errs = check_includes(tmp)
        if not any("a.cpp:2" in e for e in errs) or not any("b.cpp:2" in e for e in errs) or len(errs) != 2:
            failures.append(f"planted includes not reported exactly: {errs}")
    for f in failures:
        print("self-test:", f)
    return 1 if failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--graph")
    ap.add_argument("--source")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test()
    if not a.graph or not a.source:
        ap.error("--graph and --source are required")
    errors = check_graph(read_graph(a.graph)) + check_includes(a.source)
    for e in errors:
        print(e)
    if not errors:
        print(f"layering: {len(read_graph(a.graph))} targets and the includes of {len(FOLDERS)} folders follow the rules")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
