#!/usr/bin/env python3
"""End-to-end test of `duet render` (run by ctest): for each bundled problem, plan it
(or take its bundled solution; duet check must accept it), render the SVG and the HTML animation, and check
  * the SVG parses as XML (xml.etree), its root is <svg>;
  * it has exactly one <path class="motion ..."> per arm per operation, with data-op
    and data-arm naming each (op, arm) pair once, and the number of operations equals
    the solution file's;
  * one <polygon class="obstacle"> per obstacle, a grown outline when there are obstacles;
  * the HTML holds the same SVG (parsable, same motion paths), a script, and no
    external asset (no src= / href= / url( pointing anywhere, no <link>).
Usage: check_render.py DUET EXAMPLES_DIR
"""
import json
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def motion_pairs(root):
    pairs = []
    for e in root.iter(SVG + "path"):
        if "motion" in e.get("class", "").split():
            pairs.append((int(e.get("data-op")), int(e.get("data-arm"))))
    return pairs


def check_svg_root(root, problem, solution, what):
    if root.tag != SVG + "svg":
        fail(f"{what}: root is {root.tag}")
    n_ops = len(solution["operations"])
    pairs = motion_pairs(root)
    expected = [(k, a) for k in range(n_ops) for a in (0, 1)]
    if sorted(pairs) != expected:
        fail(f"{what}: motion paths {sorted(pairs)[:6]}... ({len(pairs)}) != one per arm per operation ({len(expected)})")
    obstacles = [e for e in root.iter(SVG + "polygon") if e.get("class") == "obstacle"]
    if len(obstacles) != len(problem.get("obstacles", [])):
        fail(f"{what}: {len(obstacles)} obstacle polygons for {len(problem.get('obstacles', []))} obstacles")
    grown = [e for e in root.iter(SVG + "path") if e.get("class") == "grown"]
    if problem.get("obstacles") and not grown:
        fail(f"{what}: no grown outline")
    print(f"ok {what}: {n_ops} operations, {len(pairs)} motion paths, {len(obstacles)} obstacles, {len(grown)} grown outlines")


def main():
    duet, examples = sys.argv[1], sys.argv[2]
    tmp = tempfile.mkdtemp(prefix="duet-render-test-")
    cases = [("picker-6.json", "picker-6.solution.json"), ("picker-12-obstacles.json", None),
             ("picker-10-polygons.json", "picker-10-polygons.solution.json"),
             ("picker-10-split-reach.json", None)]
    for prob_name, sol_name in cases:
        prob = os.path.join(examples, prob_name)
        if sol_name:
            sol = os.path.join(examples, sol_name)
        else:
            sol = os.path.join(tmp, prob_name + ".solution.json")
            subprocess.run([duet, "--quiet", "solve", prob, "--method", "tom", "--lazy", "--out", sol], check=True,
                           stdout=subprocess.DEVNULL)
        if subprocess.run([duet, "check", "--brief", prob, sol], stdout=subprocess.DEVNULL).returncode != 0:
            fail(f"duet check rejects {sol}")
        svg = os.path.join(tmp, prob_name + ".svg")
        html = os.path.join(tmp, prob_name + ".html")
        r = subprocess.run([duet, "render", prob, sol, "--svg", svg, "--html", html], capture_output=True, text=True)
        if r.returncode != 0:
            fail(f"duet render {prob_name}: exit {r.returncode}: {r.stderr}")
        problem = json.load(open(prob))
        solution = json.load(open(sol))
        check_svg_root(ET.parse(svg).getroot(), problem, solution, prob_name + " svg")
        text = open(html, encoding="utf-8").read()
        m = re.search(r"<svg\b.*?</svg>", text, re.S)
        if not m:
            fail(f"{prob_name}: no inline SVG in the HTML")
        check_svg_root(ET.fromstring(m.group(0)), problem, solution, prob_name + " html")
        if "<script>" not in text:
            fail(f"{prob_name}: no player script")
        outside = text.replace('xmlns="http://www.w3.org/2000/svg"', "").replace("'http://www.w3.org/2000/svg'", "")
        for pat in (r"\bsrc\s*=", r"\bhref\s*=", r"url\(", r"<link\b", r"https?://"):
            if re.search(pat, outside):
                fail(f"{prob_name}: the HTML refers to an external asset ({pat})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
