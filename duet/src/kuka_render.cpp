// Pictures of Kuka plans: a top-view SVG and a self-contained HTML page with a 3-D
// view drawn by a small canvas-2D perspective renderer (no WebGL, no library).
//
// The timeline. Operation i of a synchronous plan starts when operation i - 1 ends
// (at the later of its arms' last waypoints); a smoothed plan (Solution::schedule)
// gives each arm's waypoints in plan time directly. An arm's configuration at plan
// time t is the linear interpolation of its waypoints (joint space, as the solution
// format defines it), held before its first and after its last. The page is given,
// for every sample time (a grid of `kFrameStep` seconds plus every waypoint time, so
// that a waypoint is shown exactly), each arm's chain of link points from forward
// kinematics (base origin, shoulder, elbow, wrist centre, flange, tool point) and the
// tool's x and y axes, rounded to 0.1 mm; it interpolates those points linearly between
// two samples. An object rests at its start until the first transfer that carries it,
// moves with the tool of the carrying arm (the held box of scene::heldBox: its top face
// centre at the tool point, its axes along the tool's) and rests at its goal after it.
#include "kuka_render.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "duet/core/errors.h"
#include "duet/geometry/kuka_arm.h"
#include "duet/scene/kuka_scene.h"

namespace duet::detail {
namespace {

constexpr double kFrameStep = 0.1;      // seconds between regular samples
constexpr std::size_t kMaxGrid = 4000;  // regular samples at most (the step grows beyond)

std::string esc(const std::string& s) { return xmlEscape(s); }

double round4(double v) { return std::round(v * 1e4) / 1e4; }

struct TimedQ {
  double t;
  Eigen::VectorXd q;
};

// One arm's part of one operation in plan time.
struct Segment {
  int op = 0;
  int object = core::kIdle;  // carried object (transfers), or kIdle
  bool transfer = false;
  std::vector<TimedQ> pts;
};

// The plan as per-arm timelines, with the kinematics of both arms.
class Timeline {
 public:
  Timeline(const core::Problem& p, const core::Solution& s, const RenderOptions& o) {
    for (int k = 0; k < core::kNumArms; ++k)
      arms_.push_back(scene::kukaArm(p.arms[static_cast<std::size_t>(k)]));
    const bool smoothed = s.schedule && s.schedule->arms[0].size() == s.operations.size() &&
                          s.schedule->arms[1].size() == s.operations.size();
    double offset = 0;
    for (std::size_t i = 0; i < s.operations.size(); ++i) {
      const core::Operation& op = s.operations[i];
      double duration = 0;
      for (int k = 0; k < core::kNumArms; ++k) {
        const std::size_t ku = static_cast<std::size_t>(k);
        const std::vector<core::Waypoint>& path = smoothed ? s.schedule->arms[ku][i] : op.arms[ku].path;
        Segment seg;
        seg.op = static_cast<int>(i);
        seg.transfer = op.kind == core::OperationKind::kTransfer;
        seg.object = seg.transfer ? op.arms[ku].object : core::kIdle;
        for (std::size_t j = 0; j < path.size(); ++j) {
          const core::Waypoint& w = path[j];
          bool ok = w.q.size() == static_cast<std::size_t>(core::kKukaJoints) && std::isfinite(w.t);
          for (double v : w.q) ok = ok && std::isfinite(v);
          if (!ok) {
            throw core::InputError(
                o.solution_file, fmt::format("/operations/{}/arms/{}/path/{}", i, k, j),
                "render needs Kuka waypoints with a finite time and 7 finite joint angles");
          }
          seg.pts.push_back({(smoothed ? 0.0 : offset) + w.t, scene::jointVector(w.q)});
          duration = std::max(duration, w.t);
        }
        segs_[ku].push_back(std::move(seg));
      }
      offset += duration;
    }
    for (int k = 0; k < core::kNumArms; ++k) {
      const std::size_t ku = static_cast<std::size_t>(k);
      for (const Segment& seg : segs_[ku])
        for (const TimedQ& tq : seg.pts) flat_[ku].push_back(tq);
      std::stable_sort(flat_[ku].begin(), flat_[ku].end(),
                       [](const TimedQ& a, const TimedQ& b) { return a.t < b.t; });
      if (flat_[ku].empty()) {
        flat_[ku].push_back({0.0, scene::jointVector(p.arms[ku].home_joints)});
      }
      for (const TimedQ& tq : flat_[ku]) total_ = std::max(total_, tq.t);
    }
  }

  double total() const { return total_; }
  const std::vector<Segment>& segments(int k) const { return segs_[static_cast<std::size_t>(k)]; }
  const geometry::KukaArm& arm(int k) const { return arms_[static_cast<std::size_t>(k)]; }

  Eigen::VectorXd at(int k, double t) const {
    const std::vector<TimedQ>& f = flat_[static_cast<std::size_t>(k)];
    if (t <= f.front().t) return f.front().q;
    for (std::size_t j = 0; j + 1 < f.size(); ++j) {
      if (t <= f[j + 1].t) {
        const double dt = f[j + 1].t - f[j].t;
        const double u = dt > 0 ? (t - f[j].t) / dt : 1.0;
        return f[j].q + u * (f[j + 1].q - f[j].q);
      }
    }
    return f.back().q;
  }

  // Sample times: the grid and every waypoint time, sorted, without near-duplicates.
  std::vector<double> sampleTimes() const {
    std::vector<double> ts;
    const double step = std::max(kFrameStep, total_ / static_cast<double>(kMaxGrid));
    for (std::size_t j = 0; static_cast<double>(j) * step < total_; ++j)
      ts.push_back(static_cast<double>(j) * step);
    ts.push_back(total_);
    for (const auto& f : flat_)
      for (const TimedQ& tq : f) ts.push_back(tq.t);
    std::sort(ts.begin(), ts.end());
    std::vector<double> out;
    for (double t : ts)
      if (out.empty() || t - out.back() > 1e-9) out.push_back(t);
    return out;
  }

 private:
  std::vector<geometry::KukaArm> arms_;
  std::array<std::vector<Segment>, core::kNumArms> segs_;
  std::array<std::vector<TimedQ>, core::kNumArms> flat_;
  double total_ = 0;
};

// The chain points of arm k at q (frames 0, 1, 3, 5, 7, 8 of KukaArm::frames) and the
// tool's x and y axes: 24 numbers.
void appendChain(const geometry::KukaArm& arm, const Eigen::VectorXd& q, nlohmann::json& out) {
  const std::array<Eigen::Isometry3d, 9> f = arm.frames(q);
  for (int i : {0, 1, 3, 5, 7, 8}) {
    const Eigen::Vector3d p = f[static_cast<std::size_t>(i)].translation();
    for (int c = 0; c < 3; ++c) out.push_back(round4(p[c]));
  }
  const Eigen::Matrix3d r = f[8].linear();
  for (int col = 0; col < 2; ++col)
    for (int c = 0; c < 3; ++c) out.push_back(round4(r(c, col)));
}

// The eight corners of a box of extents `size` whose bottom face centre is at `pose`.
nlohmann::json boxCorners(const core::Pose& pose, const std::array<double, 3>& size) {
  const Eigen::Isometry3d t = scene::poseTransform(pose);
  nlohmann::json c = nlohmann::json::array();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1 ? 0.5 : -0.5) * size[0], (i & 2 ? 0.5 : -0.5) * size[1],
                                (i & 4 ? 1.0 : 0.0) * size[2]);
    const Eigen::Vector3d w = t * local;
    for (int k = 0; k < 3; ++k) c.push_back(round4(w[k]));
  }
  return c;
}

nlohmann::json blockCorners(const core::Block& b) {
  const geometry::Box3 box = scene::blockBox(b);
  nlohmann::json c = nlohmann::json::array();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d local((i & 1 ? 1 : -1) * box.half_extents[0],
                                (i & 2 ? 1 : -1) * box.half_extents[1],
                                (i & 4 ? 1 : -1) * box.half_extents[2]);
    const Eigen::Vector3d w = box.pose * local;
    for (int k = 0; k < 3; ++k) c.push_back(round4(w[k]));
  }
  return c;
}

// Table coordinates (metres, y up) to top-view pixels (y down).
struct TopFrame {
  double min_x = 0, max_y = 0, scale = 1, width = 0, height = 0;
  double px(double x) const { return (x - min_x) * scale; }
  double py(double y) const { return (max_y - y) * scale; }
  std::string pt(double x, double y) const { return fmt::format("{:.2f},{:.2f}", px(x), py(y)); }
};

std::string rectPoints(const TopFrame& f, double cx, double cy, double yaw, double sx, double sy) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  std::string pts;
  for (auto [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const double lx = 0.5 * u * sx, ly = 0.5 * v * sy;
    pts += f.pt(cx + c * lx - s * ly, cy + s * lx + c * ly) + " ";
  }
  return pts;
}

void checkOptions(const RenderOptions& o) {
  if (!(o.width_px > 0) || !std::isfinite(o.width_px)) {
    throw core::InputError("render", "--width", "width must be a positive number of pixels",
                           fmt::format("{}", o.width_px));
  }
}

std::string topViewSvg(const core::Problem& p, const core::Solution& s, const RenderOptions& o,
                       const Timeline& tl, TopFrame* frame_out = nullptr) {
  // Tool-point paths per operation and arm, each segment subdivided into joint steps of
  // at most 0.05 rad so that the drawn curve follows the arm's real tool path.
  std::vector<std::array<std::vector<Eigen::Vector3d>, core::kNumArms>> paths(s.operations.size());
  double lo_x = p.table.min.x, lo_y = p.table.min.y, hi_x = p.table.max.x, hi_y = p.table.max.y;
  auto grow = [&](double x, double y, double r) {
    lo_x = std::min(lo_x, x - r);
    lo_y = std::min(lo_y, y - r);
    hi_x = std::max(hi_x, x + r);
    hi_y = std::max(hi_y, y + r);
  };
  for (const core::Arm& a : p.arms) grow(a.base.x, a.base.y, 0.12);
  for (int k = 0; k < core::kNumArms; ++k) {
    for (const Segment& seg : tl.segments(k)) {
      auto& out = paths[static_cast<std::size_t>(seg.op)][static_cast<std::size_t>(k)];
      for (std::size_t j = 0; j < seg.pts.size(); ++j) {
        if (j == 0) {
          out.push_back(tl.arm(k).frames(seg.pts[0].q)[8].translation());
          continue;
        }
        const Eigen::VectorXd& a = seg.pts[j - 1].q;
        const Eigen::VectorXd& b = seg.pts[j].q;
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
        for (int m = 1; m <= n; ++m)
          out.push_back(tl.arm(k).frames(a + (static_cast<double>(m) / n) * (b - a))[8].translation());
      }
      for (const Eigen::Vector3d& v : out) grow(v.x(), v.y(), 0.02);
    }
  }
  TopFrame f;
  const double margin = 0.05 * std::max(hi_x - lo_x, hi_y - lo_y);
  f.min_x = lo_x - margin;
  f.max_y = hi_y + margin;
  f.scale = o.width_px / (hi_x - lo_x + 2 * margin);
  f.width = o.width_px;
  f.height = (hi_y - lo_y + 2 * margin) * f.scale + 60;
  if (frame_out) *frame_out = f;

  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"plan\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.2f} {1:.2f}\" font-family=\"sans-serif\" font-size=\"12\">\n",
      f.width, f.height);
  svg += "<title>" + esc(o.title.empty() ? "duet plan (top view)" : o.title + " (top view)") + "</title>\n";
  svg += fmt::format(
      "<rect class=\"table\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#f2f0ea\" "
      "stroke=\"#b8b4a8\"/>\n",
      f.px(p.table.min.x), f.py(p.table.max.y), (p.table.max.x - p.table.min.x) * f.scale,
      (p.table.max.y - p.table.min.y) * f.scale);
  svg += "<g class=\"blocks\">\n";
  for (const core::Block& b : p.blocks) {
    svg += "<polygon class=\"block\" points=\"" +
           rectPoints(f, b.centre.x, b.centre.y, b.centre.yaw.value_or(0.0), b.size[0], b.size[1]) +
           "\" fill=\"#4a4a4a\"/>\n";
  }
  svg += "</g>\n<g class=\"objects\">\n";
  for (const core::Object& ob : p.objects) {
    svg += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#bbb\"/>\n",
                       f.px(ob.start.x), f.py(ob.start.y), f.px(ob.goal.x), f.py(ob.goal.y));
    svg += "<polygon class=\"start\" points=\"" +
           rectPoints(f, ob.start.x, ob.start.y, ob.start.yaw.value_or(0.0), ob.size[0], ob.size[1]) +
           "\" fill=\"#e0a030\"/>\n";
    svg += "<polygon class=\"goal\" points=\"" +
           rectPoints(f, ob.goal.x, ob.goal.y, ob.goal.yaw.value_or(0.0), ob.size[0], ob.size[1]) +
           "\" fill=\"none\" stroke=\"#2a9d4a\" stroke-width=\"1.5\"/>\n";
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"10\" fill=\"#555\">{}</text>\n",
                       f.px(ob.start.x) + 6, f.py(ob.start.y) - 6, esc(ob.name));
  }
  svg += "</g>\n<g class=\"bases\">\n";
  for (int a = 0; a < core::kNumArms; ++a) {
    const core::Arm& arm = p.arms[static_cast<std::size_t>(a)];
    const double r = tl.arm(a).options().link_radius * f.scale;
    svg += fmt::format(
        "<circle class=\"base\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"{}\" fill-opacity=\"0.3\" "
        "stroke=\"{}\"/>\n<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"{}\" text-anchor=\"middle\">{}</text>\n",
        f.px(arm.base.x), f.py(arm.base.y), r, kArmColour[a], kArmColour[a], f.px(arm.base.x),
        f.py(arm.base.y) - r - 4, kArmColour[a], esc(arm.name));
  }
  svg += "</g>\n<g class=\"motions\">\n";
  for (std::size_t i = 0; i < s.operations.size(); ++i) {
    const bool transfer = s.operations[i].kind == core::OperationKind::kTransfer;
    for (int a = 0; a < core::kNumArms; ++a) {
      const auto& pts = paths[i][static_cast<std::size_t>(a)];
      std::string d;
      for (std::size_t k = 0; k < pts.size(); ++k) d += (k == 0 ? "M" : " L") + f.pt(pts[k].x(), pts[k].y());
      svg += fmt::format(
          "<path class=\"motion arm-{0} {1}\" data-op=\"{2}\" data-arm=\"{0}\" d=\"{3}\" fill=\"none\" "
          "stroke=\"{4}\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"{5}/>\n",
          a, transfer ? "transfer" : "transit", i, d, kArmColour[a],
          transfer ? "" : " stroke-dasharray=\"6 4\"");
    }
  }
  svg += "</g>\n<g class=\"tools\"></g>\n";
  const double ly = f.height - 40;
  svg += fmt::format(
      "<g class=\"legend\"><text x=\"10\" y=\"{:.2f}\">{}</text>\n<text x=\"10\" y=\"{:.2f}\" fill=\"#555\">"
      "tool-point paths seen from above; solid: transfer, dashed: transit; filled: start, outline: goal"
      "</text></g>\n</svg>\n",
      ly,
      esc(fmt::format("{}method {}, {} space, status {}, {} operations{}",
                      o.title.empty() ? "" : o.title + ": ", s.method, duet::toString(s.space),
                      duet::toString(s.status), s.operations.size(),
                      s.cost ? fmt::format(", cost {:.4f}", *s.cost) : "")),
      ly + 18);
  return svg;
}

// The player: projection, painter's-order drawing, controls. DATA is defined before it.
constexpr const char* kPlayerJs = R"JS((function () {
  const cv = document.getElementById('view'), g = cv.getContext('2d');
  const W = cv.width, H = cv.height;
  const cam = Object.assign({}, DATA.camera);
  const T = DATA.times, NF = T.length, total = DATA.total;
  // Corner lists arrive flat (x, y, z, x, y, z, ...).
  const corners8 = f => { const out = []; for (let i = 0; i < 8; ++i) out.push([f[3 * i], f[3 * i + 1], f[3 * i + 2]]); return out; };
  DATA.objects.forEach(o => { o.start = corners8(o.start); o.goal = corners8(o.goal); });
  DATA.blocks = DATA.blocks.map(corners8);
  let time = 0, playing = false, last = null;
  const hash = new URLSearchParams(location.hash.slice(1));
  if (hash.has('t')) time = Math.min(Math.max(Number(hash.get('t')) || 0, 0), total);
  ['az', 'el', 'dist'].forEach(k => { if (hash.has(k)) cam[k] = Number(hash.get(k)); });
  const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const norm = a => { const l = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / l, a[1] / l, a[2] / l]; };
  // Camera: eye on a sphere around the target (azimuth from +x, elevation above the table,
  // degrees), looking at the target with z up; pinhole with vertical field of view fov.
  let eye, R, U, F, foc;
  const setCamera = () => {
    const az = cam.az * Math.PI / 180, el = cam.el * Math.PI / 180;
    eye = [cam.target[0] + cam.dist * Math.cos(el) * Math.cos(az), cam.target[1] + cam.dist * Math.cos(el) * Math.sin(az),
           cam.target[2] + cam.dist * Math.sin(el)];
    F = norm(sub(cam.target, eye)); R = norm(cross(F, [0, 0, 1])); U = cross(R, F);
    foc = (H / 2) / Math.tan(cam.fov * Math.PI / 360);
  };
  // World point -> [screen x, screen y, depth].
  const proj = p => { const d = sub(p, eye); const z = Math.max(dot(d, F), 1e-3);
    return [W / 2 + foc * dot(d, R) / z, H / 2 - foc * dot(d, U) / z, z]; };
  const pts = (flat, off, n) => { const out = []; for (let i = 0; i < n; ++i) out.push([flat[off + 3 * i], flat[off + 3 * i + 1], flat[off + 3 * i + 2]]); return out; };
  // Chain of arm a at time t: 6 points and the tool axes, interpolated between samples.
  const chain = (a, t) => {
    let j = 0, lo = 0, hi = NF - 1;
    while (lo < hi) { const m = (lo + hi + 1) >> 1; if (T[m] <= t) lo = m; else hi = m - 1; }
    j = lo;
    const A = DATA.frames[a][j], B = DATA.frames[a][Math.min(j + 1, NF - 1)];
    const u = j + 1 < NF && T[j + 1] > T[j] ? Math.min(Math.max((t - T[j]) / (T[j + 1] - T[j]), 0), 1) : 0;
    const v = A.map((x, i) => x + u * (B[i] - x));
    return { p: pts(v, 0, 6), x: norm(v.slice(18, 21)), y: norm(v.slice(21, 24)) };
  };
  // The eight corners of the box held by a tool (x, y axes and point tp), extents s.
  const heldCorners = (c, s) => {
    const z = cross(c.x, c.y), tp = c.p[5], out = [];
    for (let i = 0; i < 8; ++i) {
      const lx = (i & 1 ? 0.5 : -0.5) * s[0], ly = (i & 2 ? 0.5 : -0.5) * s[1], lz = (i & 4 ? 0 : 1) * s[2];
      out.push([0, 1, 2].map(k => tp[k] + lx * c.x[k] + ly * c.y[k] + lz * z[k]));
    }
    return out;
  };
  const FACES = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
  const shade = (hex, k) => { const n = parseInt(hex.slice(1), 16);
    const c = [n >> 16, (n >> 8) & 255, n & 255].map(v => Math.round(Math.min(255, v * k)));
    return `rgb(${c[0]},${c[1]},${c[2]})`; };
  const LIGHT = norm([0.3, -0.5, 0.8]);
  // A box (8 corners) as its camera-facing faces, shaded by the light.
  const boxPrims = (corners, colour, prims) => {
    const ctr = [0, 1, 2].map(k => corners.reduce((s, c) => s + c[k], 0) / 8);
    FACES.forEach(f => {
      const c = f.map(i => corners[i]);
      const mid = [0, 1, 2].map(k => (c[0][k] + c[1][k] + c[2][k] + c[3][k]) / 4);
      const n = norm(sub(mid, ctr));
      if (dot(n, sub(eye, mid)) <= 0) return;
      const q = c.map(proj);
      prims.push({ z: proj(mid)[2], draw: () => {
        g.beginPath(); q.forEach((p, i) => i ? g.lineTo(p[0], p[1]) : g.moveTo(p[0], p[1])); g.closePath();
        g.fillStyle = shade(colour, 0.6 + 0.4 * Math.abs(dot(n, LIGHT))); g.fill();
        g.strokeStyle = 'rgba(0,0,0,0.35)'; g.lineWidth = 1; g.stroke(); } });
    });
  };
  const wire = (corners, colour) => {
    const q = corners.map(proj);
    g.strokeStyle = colour; g.lineWidth = 1.5; g.setLineDash([4, 3]);
    [[0, 1], [1, 3], [3, 2], [2, 0], [4, 5], [5, 7], [7, 6], [6, 4], [0, 4], [1, 5], [2, 6], [3, 7]].forEach(([a, b]) => {
      g.beginPath(); g.moveTo(q[a][0], q[a][1]); g.lineTo(q[b][0], q[b][1]); g.stroke(); });
    g.setLineDash([]);
  };
  // Where object k is at time t: null (resting; start or goal) or the carrying arm.
  const objectState = (k, t) => {
    const cs = DATA.objects[k].carries;
    for (const c of cs) if (t >= c.t0 && t <= c.t1) return { arm: c.arm };
    return { rest: cs.length && t > cs[cs.length - 1].t1 ? 'goal' : 'start' };
  };
  const probe = document.getElementById('probe');
  const draw = () => {
    setCamera();
    g.fillStyle = '#ffffff'; g.fillRect(0, 0, W, H);
    // Table top, drawn first: everything stands on it.
    const tb = DATA.table, tq = [[tb[0], tb[1], 0], [tb[2], tb[1], 0], [tb[2], tb[3], 0], [tb[0], tb[3], 0]].map(proj);
    g.beginPath(); tq.forEach((p, i) => i ? g.lineTo(p[0], p[1]) : g.moveTo(p[0], p[1])); g.closePath();
    g.fillStyle = '#ece6d6'; g.fill(); g.strokeStyle = '#a89f88'; g.lineWidth = 1.5; g.stroke();
    DATA.objects.forEach(o => wire(o.goal, '#2a9d4a'));
    const prims = [];
    DATA.blocks.forEach(b => boxPrims(b, '#5a5a5a', prims));
    const chains = [0, 1].map(a => chain(a, time));
    DATA.objects.forEach((o, k) => {
      const s = objectState(k, time);
      boxPrims(s.arm !== undefined ? heldCorners(chains[s.arm], o.size) : o[s.rest], s.arm !== undefined ? '#f0b040' : '#e0a030', prims);
    });
    const projected = [];
    chains.forEach((c, a) => {
      const colour = DATA.colours[a];
      const q = c.p.map(proj);
      projected.push(q.map(p => [Math.round(p[0] * 10) / 10, Math.round(p[1] * 10) / 10]));
      // Link capsules (radius r), the tool's shortened by its radius: thick round strokes.
      const z = cross(c.x, c.y), tipEnd = [0, 1, 2].map(k => c.p[5][k] - DATA.toolRadius * z[k]);
      const segs = [[c.p[0], c.p[1], DATA.linkRadius], [c.p[1], c.p[2], DATA.linkRadius], [c.p[2], c.p[3], DATA.linkRadius],
                    [c.p[3], c.p[4], DATA.linkRadius], [c.p[4], tipEnd, DATA.toolRadius]];
      segs.forEach(([p0, p1, r], i) => {
        const a0 = proj(p0), a1 = proj(p1);
        prims.push({ z: (a0[2] + a1[2]) / 2 + 1e-4 * i, draw: () => {
          g.strokeStyle = colour; g.lineCap = 'round';
          g.lineWidth = Math.max(2, 2 * r * foc / ((a0[2] + a1[2]) / 2));
          g.beginPath(); g.moveTo(a0[0], a0[1]); g.lineTo(a1[0], a1[1]); g.stroke(); } });
      });
    });
    prims.sort((p, q) => q.z - p.z).forEach(p => p.draw());
    // Joint markers on top (small dark dots at shoulder, elbow, wrist, flange).
    chains.forEach(c => c.p.slice(1, 5).map(proj).forEach(p => { g.fillStyle = 'rgba(0,0,0,0.45)'; g.beginPath(); g.arc(p[0], p[1], 2.5, 0, 2 * Math.PI); g.fill(); }));
    probe.textContent = JSON.stringify({ t: time, points: projected });
    updateTop(chains);
    status();
  };
  // Top view: the two tool points as moving dots.
  const NS = 'http://www.w3.org/2000/svg', topSvg = document.getElementById('plan');
  const tools = [0, 1].map(a => { const c = document.createElementNS(NS, 'circle'); c.setAttribute('r', 5);
    c.setAttribute('fill', DATA.colours[a]); c.setAttribute('stroke', '#000'); topSvg.querySelector('.tools').appendChild(c); return c; });
  const updateTop = chains => chains.forEach((c, a) => {
    tools[a].setAttribute('cx', DATA.top.scale * (c.p[5][0] - DATA.top.minX));
    tools[a].setAttribute('cy', DATA.top.scale * (DATA.top.maxY - c.p[5][1])); });
  const scrub = document.getElementById('scrub'), stat = document.getElementById('status');
  const opAt = t => { let i = 0; while (i + 1 < DATA.opStarts.length && t >= DATA.opStarts[i + 1]) ++i; return i; };
  const status = () => {
    stat.textContent = DATA.opStarts.length ? `operation ${opAt(time)} of ${DATA.opStarts.length}, t = ${time.toFixed(2)} / ${total.toFixed(2)} s` : 'no operations';
    if (!scrub.matches(':active')) scrub.value = total > 0 ? Math.round(1000 * time / total) : 0;
  };
  const playBtn = document.getElementById('play');
  const tick = now => {
    if (!playing) return;
    if (last !== null) time += (now - last) / 1000 * Number(document.getElementById('speed').value);
    last = now;
    if (time >= total) { time = total; playing = false; playBtn.textContent = 'Play'; }
    draw();
    if (playing) requestAnimationFrame(tick);
  };
  playBtn.addEventListener('click', () => {
    playing = !playing; playBtn.textContent = playing ? 'Pause' : 'Play';
    if (playing) { if (time >= total) time = 0; last = null; requestAnimationFrame(tick); }
  });
  scrub.addEventListener('input', () => { time = total * Number(scrub.value) / 1000; draw(); });
  // Orbit (drag), zoom (wheel), reset (button).
  let drag = null;
  cv.addEventListener('mousedown', e => { drag = [e.clientX, e.clientY]; });
  window.addEventListener('mouseup', () => { drag = null; });
  window.addEventListener('mousemove', e => {
    if (!drag) return;
    cam.az -= 0.4 * (e.clientX - drag[0]); cam.el = Math.min(89, Math.max(2, cam.el + 0.4 * (e.clientY - drag[1])));
    drag = [e.clientX, e.clientY]; draw(); });
  cv.addEventListener('wheel', e => { e.preventDefault(); cam.dist = Math.min(20, Math.max(0.3, cam.dist * Math.exp(0.001 * e.deltaY))); draw(); }, { passive: false });
  document.getElementById('reset').addEventListener('click', () => { Object.assign(cam, DATA.camera); draw(); });
  draw();
})();
)JS";

}  // namespace

std::string renderKukaSvg(const core::Problem& problem, const core::Solution& solution,
                          const RenderOptions& options) {
  checkOptions(options);
  const Timeline tl(problem, solution, options);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + topViewSvg(problem, solution, options, tl);
}

std::string renderKukaHtml(const core::Problem& problem, const core::Solution& solution,
                           const RenderOptions& options) {
  checkOptions(options);
  const Timeline tl(problem, solution, options);
  const std::vector<double> times = tl.sampleTimes();
  nlohmann::json frames = nlohmann::json::array();
  for (int k = 0; k < core::kNumArms; ++k) {
    nlohmann::json per = nlohmann::json::array();
    for (double t : times) {
      nlohmann::json f = nlohmann::json::array();
      appendChain(tl.arm(k), tl.at(k, t), f);
      per.push_back(std::move(f));
    }
    frames.push_back(std::move(per));
  }
  nlohmann::json ts = nlohmann::json::array();
  for (double t : times) ts.push_back(std::round(t * 1e6) / 1e6);
  // Objects: resting corners at start and goal, and the intervals in which an arm carries them.
  nlohmann::json objects = nlohmann::json::array();
  for (const core::Object& ob : problem.objects) {
    objects.push_back({{"name", ob.name},
                       {"size", {ob.size[0], ob.size[1], ob.size[2]}},
                       {"start", boxCorners(ob.start, ob.size)},
                       {"goal", boxCorners(ob.goal, ob.size)},
                       {"carries", nlohmann::json::array()}});
  }
  for (int k = 0; k < core::kNumArms; ++k) {
    for (const Segment& seg : tl.segments(k)) {
      if (!seg.transfer || seg.object < 0 || seg.object >= problem.numObjects() || seg.pts.empty()) continue;
      objects[static_cast<std::size_t>(seg.object)]["carries"].push_back(
          {{"arm", k}, {"t0", seg.pts.front().t}, {"t1", seg.pts.back().t}});
    }
  }
  nlohmann::json blocks = nlohmann::json::array();
  for (const core::Block& b : problem.blocks) blocks.push_back(blockCorners(b));
  nlohmann::json op_starts = nlohmann::json::array();
  {
    std::vector<double> starts(solution.operations.size(), 0.0);
    for (int k = 0; k < core::kNumArms; ++k)
      for (const Segment& seg : tl.segments(k))
        if (!seg.pts.empty() && k == 0) starts[static_cast<std::size_t>(seg.op)] = seg.pts.front().t;
    for (double s : starts) op_starts.push_back(s);
  }
  // The default camera looks at the middle of the table and arm bases from the front
  // (the -y side), 35 degrees above the table.
  double lo_x = problem.table.min.x, hi_x = problem.table.max.x, lo_y = problem.table.min.y,
         hi_y = problem.table.max.y;
  for (const core::Arm& a : problem.arms) {
    lo_x = std::min(lo_x, a.base.x);
    hi_x = std::max(hi_x, a.base.x);
    lo_y = std::min(lo_y, a.base.y);
    hi_y = std::max(hi_y, a.base.y);
  }
  const double extent = std::max(hi_x - lo_x, hi_y - lo_y);
  const double height_px = std::round(options.width_px * 0.62);
  // The top view and its mapping, for the moving tool dots.
  TopFrame top;
  const std::string svg = topViewSvg(problem, solution, options, tl, &top);
  const nlohmann::json data = {
      {"times", ts},
      {"total", tl.total()},
      {"frames", frames},
      {"objects", objects},
      {"blocks", blocks},
      {"table", {problem.table.min.x, problem.table.min.y, problem.table.max.x, problem.table.max.y}},
      {"linkRadius", tl.arm(0).options().link_radius},
      {"toolRadius", tl.arm(0).options().tool_radius},
      {"colours", {kArmColour[0], kArmColour[1]}},
      {"opStarts", op_starts},
      {"camera",
       {{"target", {0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y), 0.3}},
        {"az", -70.0},
        {"el", 35.0},
        {"dist", 1.6 * extent},
        {"fov", 45.0}}},
      {"top", {{"minX", top.min_x}, {"maxY", top.max_y}, {"scale", top.scale}}}};
  std::string json = data.dump();
  for (std::size_t k = json.find("</"); k != std::string::npos; k = json.find("</", k))
    json.replace(k, 2, "<\\/");
  const std::string title = options.title.empty() ? "duet plan" : options.title;
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     esc(title) +
                     "</title>\n<style>body{font-family:sans-serif;margin:0}#view{display:block;cursor:grab}"
                     "#controls,#about{margin:6px 8px}#controls *{vertical-align:middle}#scrub{width:420px}"
                     "#probe{display:none}</style>\n</head>\n<body>\n";
  html += fmt::format("<canvas id=\"view\" width=\"{:.0f}\" height=\"{:.0f}\"></canvas>\n", options.width_px,
                      height_px);
  html +=
      "<div id=\"controls\"><button id=\"play\">Play</button> <input id=\"scrub\" type=\"range\" min=\"0\" "
      "max=\"1000\" value=\"0\" step=\"1\"> speed <select "
      "id=\"speed\"><option>0.25</option><option>0.5</option>"
      "<option selected>1</option><option>2</option><option>4</option></select> <button id=\"reset\">reset "
      "view</button> <span id=\"status\"></span></div>\n";
  html += "<div id=\"about\">" + esc(title) +
          ": drag to orbit, wheel to zoom. Arms: link capsules of the collision model; orange: objects, "
          "dashed green: goals, grey: blocks.</div>\n<pre id=\"probe\"></pre>\n";
  html += svg;
  html += "<script>\nconst DATA = " + json + ";\n" + kPlayerJs + "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace duet::detail
