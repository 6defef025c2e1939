#!/usr/bin/env python3
"""End-to-end test of `duet render` on a Kuka plan, in a real headless browser.

1. `duet render PROBLEM SOLUTION --svg --html` (duet check must accept the solution).
2. The top-view SVG parses and has one motion path per arm per operation; the HTML has
   no external asset.
3. The link points the page embeds equal this script's own forward kinematics of the
   solution's joints (the chain of docs/kuka.md, written out below with numpy, not
   duet's code) at every waypoint time, within 0.2 mm.
4. For two plan times (t = 0 and a waypoint in the middle of the plan) headless
   chromium takes a screenshot of the page opened at `#t=T` and dumps its DOM:
   * the screenshot is not blank (many colours, much of the canvas not white);
   * the projected link points the page reports (its hidden #probe element) are within
     0.5 px of this script's projection of its own kinematics with the camera the page
     embeds (pinhole, eye on a sphere around the target);
   * pixels in each arm's colour are there: at >= 70 % of the sample points along each
     arm's projected links (per arm), a 7x7 window around the point holds the colour;
     and >= 97 % of all pixels of an arm's colour lie within the projected capsule
     outline (half the drawn stroke width + 4 px) of that arm's links: the arm is drawn
     where the kinematics puts it, and nowhere else.
Usage: check_kuka_render.py DUET PROBLEM SOLUTION CHROMIUM   (exit 77: no chromium)
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zlib

import numpy as np

SVG = "{http://www.w3.org/2000/svg}"
COLOURS = [(0x1F, 0x6F, 0xB4), (0xD0, 0x45, 0x2B)]
WIDTH = 800  # --width of the render; the canvas is WIDTH x round(0.62 WIDTH)


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


# --- forward kinematics of the LBR iiwa chain (docs/kuka.md, "The chain") ---------
def rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


def tz(d):
    m = np.eye(4)
    m[2, 3] = d
    return m


def chain(base, q, tool=0.15):
    """Base origin, shoulder, elbow, wrist centre, flange, tool point; tool x and y axes."""
    b = np.eye(4)
    b[:3, 3] = [base["x"], base["y"], base.get("z", 0.0)]
    b = b @ rz(base.get("yaw", 0.0))
    f1 = b @ rz(q[0])
    f2 = f1 @ tz(0.360) @ ry(q[1])
    f3 = f2 @ rz(q[2])
    f4 = f3 @ tz(0.420) @ ry(q[3])
    f5 = f4 @ rz(q[4])
    f6 = f5 @ tz(0.400) @ ry(q[5])
    f7 = f6 @ rz(q[6])
    fl = f7 @ tz(0.126)
    tp = fl @ tz(tool)
    pts = [m[:3, 3] for m in (f1, f2, f4, f6, fl, tp)]
    return pts, tp[:3, 0], tp[:3, 1]


# --- camera of the page (the player's setCamera / proj) ------------------------------
def projector(cam, w, h):
    az, el = np.radians(cam["az"]), np.radians(cam["el"])
    t = np.array(cam["target"], float)
    eye = t + cam["dist"] * np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    f = (t - eye) / np.linalg.norm(t - eye)
    r = np.cross(f, [0, 0, 1.0])
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    foc = (h / 2) / np.tan(np.radians(cam["fov"]) / 2)

    def proj(p):
        d = np.asarray(p) - eye
        z = max(d @ f, 1e-3)
        return np.array([w / 2 + foc * (d @ r) / z, h / 2 - foc * (d @ u) / z, z])

    return proj, foc


# --- PNG reader (8-bit RGB/RGBA, not interlaced: what chromium writes) --------------
def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("screenshot is not a PNG")
    pos, idat, w = 8, b"", None
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                fail(f"unsupported PNG (depth {depth}, colour type {ctype}, interlace {interlace})")
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
    raw = zlib.decompress(idat)
    stride = w * bpp
    img = np.zeros((h, stride), np.uint8)
    prev = np.zeros(stride, np.int32)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        if ft == 0:
            cur = line
        elif ft == 2:
            cur = (line + prev) & 255
        else:  # 1, 3, 4 depend on the left neighbour: byte loop
            cur = np.zeros(stride, np.int32)
            for x in range(stride):
                a = cur[x - bpp] if x >= bpp else 0
                b = prev[x]
                c = prev[x - bpp] if x >= bpp else 0
                if ft == 1:
                    v = a
                elif ft == 3:
                    v = (a + b) >> 1
                else:
                    pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                    v = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                cur[x] = (line[x] + v) & 255
        img[y] = cur
        prev = cur
    return img.reshape(h, w, bpp)[:, :, :3].astype(np.int32)


def seg_dist(p, a, b):
    """Distance of points p (N x 2) to the segment a-b."""
    ab = b - a
    l2 = ab @ ab
    u = np.clip(((p - a) @ ab) / l2, 0, 1) if l2 > 0 else np.zeros(len(p))
    return np.linalg.norm(p - (a + u[:, None] * ab), axis=1)


def config_at(solution, arm, t):
    """Joints of `arm` at plan time t (synchronous plan, t a waypoint time or between)."""
    offset, pts = 0.0, []
    for op in solution["operations"]:
        dur = max(p[0] for a in op["arms"] for p in a["path"])
        pts += [(offset + p[0], np.array(p[1:])) for p in op["arms"][arm]["path"]]
        offset += dur
    if t <= pts[0][0]:
        return pts[0][1]
    for (t0, q0), (t1, q1) in zip(pts, pts[1:]):
        if t <= t1:
            u = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
            return q0 + u * (q1 - q0)
    return pts[-1][1]


def chromium(browser, url, tmp, extra):
    profile = tempfile.mkdtemp(prefix="profile-", dir=tmp)
    cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           f"--user-data-dir={profile}", "--window-size=1000,800", "--hide-scrollbars"] + extra + [url]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        fail(f"chromium exit {r.returncode}: {r.stderr[-500:]}")
    return r.stdout


def main():
    duet, prob, sol, browser = sys.argv[1:5]
    if not shutil.which(browser):
        print(f"skip: no browser at {browser}")
        return 77
    tmp = tempfile.mkdtemp(prefix="duet-kuka-render-test-")
    if subprocess.run([duet, "check", "--brief", prob, sol], stdout=subprocess.DEVNULL).returncode != 0:
        fail(f"duet check rejects {sol}")
    svg, html = os.path.join(tmp, "plan.svg"), os.path.join(tmp, "plan.html")
    r = subprocess.run([duet, "render", prob, sol, "--svg", svg, "--html", html, "--width", str(WIDTH)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"duet render: exit {r.returncode}: {r.stderr}")
    problem, solution = json.load(open(prob)), json.load(open(sol))
    n_ops = len(solution["operations"])
    root = ET.parse(svg).getroot()
    pairs = sorted((int(e.get("data-op")), int(e.get("data-arm"))) for e in root.iter(SVG + "path")
                   if "motion" in e.get("class", "").split())
    if pairs != [(k, a) for k in range(n_ops) for a in (0, 1)]:
        fail(f"top view: motion paths {pairs[:6]}... != one per arm per operation ({n_ops} operations)")
    text = open(html, encoding="utf-8").read()
    outside = text.replace('xmlns="http://www.w3.org/2000/svg"', "").replace("'http://www.w3.org/2000/svg'", "")
    for pat in (r"\bsrc\s*=", r"\bhref\s*=", r"url\(", r"<link\b", r"https?://"):
        if re.search(pat, outside):
            fail(f"the HTML refers to an external asset ({pat})")
    m = re.search(r"const DATA = (\{.*?\});\n", text, re.S)
    if not m:
        fail("no DATA in the HTML")
    data = json.loads(m.group(1))
    bases = [a["base"] for a in problem["arms"]]

    # 3. Embedded link points = own kinematics at every sample time.
    worst = 0.0
    for j, t in enumerate(data["times"]):
        for arm in (0, 1):
            pts, x, y = chain(bases[arm], config_at(solution, arm, t))
            want = np.concatenate(pts + [x, y])
            worst = max(worst, float(np.max(np.abs(np.array(data["frames"][arm][j]) - want))))
    if worst > 2e-4:
        fail(f"embedded link points differ from the kinematics by {worst:.2e} m")
    print(f"ok embedded kinematics: {len(data['times'])} samples, max deviation {worst:.1e} m")

    # 4. Screenshots at two waypoint times.
    all_t = sorted({t for t in data["times"]})
    offset, mids = 0.0, []
    for op in solution["operations"]:
        dur = max(p[0] for a in op["arms"] for p in a["path"])
        mids += [offset + p[0] for a in op["arms"] for p in a["path"]]
        offset += dur
    t_mid = sorted(mids)[len(mids) // 2]
    h = round(0.62 * WIDTH)
    proj, foc = projector(data["camera"], WIDTH, h)
    for t in (0.0, t_mid):
        url = f"file://{html}#t={t!r}"
        png = os.path.join(tmp, f"shot-{t:.3f}.png")
        chromium(browser, url, tmp, [f"--screenshot={png}"])
        dom = chromium(browser, url, tmp, ["--dump-dom"])
        pm = re.search(r'<pre id="probe">(.*?)</pre>', dom, re.S)
        if not pm:
            fail("no #probe in the page's DOM")
        probe = json.loads(pm.group(1).replace("&quot;", '"'))
        img = read_png(png)[:h, :WIDTH]
        white = np.all(img >= 250, axis=2)
        colours = len(np.unique(img.reshape(-1, 3) // 8, axis=0))
        if white.mean() > 0.95 or colours < 20:
            fail(f"t={t}: screenshot looks blank ({100 * white.mean():.0f} % white, {colours} colours)")
        for arm in (0, 1):
            pts, x, y = chain(bases[arm], config_at(solution, arm, t))
            z = np.cross(x, y)
            ends = pts[:5] + [pts[5] - data["toolRadius"] * z]
            sp = [proj(p) for p in pts]
            got = np.array(probe["points"][arm])
            dev = np.max(np.abs(got - np.array([p[:2] for p in sp])))
            if dev > 0.5:
                fail(f"t={t} arm {arm}: projected points differ from the page's by {dev:.2f} px")
            links = []
            for i in range(5):
                a, b = proj(ends[i]), proj(ends[i + 1])
                r = data["linkRadius"] if i < 4 else data["toolRadius"]
                width = max(2, 2 * r * foc / ((a[2] + b[2]) / 2))
                links.append((a[:2], b[:2], width / 2))
            col = np.array(COLOURS[arm])
            match = np.all(np.abs(img - col) <= 6, axis=2)
            hits = total = 0
            for a, b, _ in links[:4]:
                for u in (0.25, 0.5, 0.75):
                    px, py = (a + u * (b - a)).round().astype(int)
                    if 3 <= px < WIDTH - 3 and 3 <= py < h - 3:
                        total += 1
                        hits += bool(match[py - 3:py + 4, px - 3:px + 4].any())
            if total == 0 or hits < 0.7 * total:
                fail(f"t={t} arm {arm}: arm colour at {hits} of {total} link sample points")
            ys, xs = np.nonzero(match)
            p = np.stack([xs, ys], axis=1).astype(float)
            inside = np.zeros(len(p), bool)
            for a, b, half in links:
                inside |= seg_dist(p, a, b) <= half + 4
            frac = inside.mean() if len(p) else 0.0
            if len(p) < 200 or frac < 0.97:
                fail(f"t={t} arm {arm}: {len(p)} arm-coloured pixels, {100 * frac:.1f} % inside the projected links")
            print(f"ok t={t:.3f} arm {arm}: probe within {dev:.2f} px, colour at {hits}/{total} link points, "
                  f"{len(p)} arm pixels, {100 * frac:.1f} % inside the projected links")
    return 0


if __name__ == "__main__":
    sys.exit(main())
