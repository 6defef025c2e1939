#include "duet/facade/render.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "duet/core/errors.h"
#include "duet/geometry/free_space.h"
#include "duet/scene/obstacles.h"
#include "kuka_render.h"

namespace duet {
namespace detail {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace detail

namespace {

using detail::kArmColour;
using detail::xmlEscape;

// Table coordinates (metres, y up) to picture pixels (y down).
struct Frame {
  double min_x = 0, max_y = 0, scale = 1;
  double width = 0, height = 0;
  double px(double x) const { return (x - min_x) * scale; }
  double py(double y) const { return (max_y - y) * scale; }
  std::string pt(double x, double y) const { return fmt::format("{:.2f},{:.2f}", px(x), py(y)); }
};

// The planar centre of a waypoint; InputError unless it has two finite coordinates.
core::Point2 waypointAt(const core::Waypoint& w, const RenderOptions& o, std::size_t op, int arm,
                        std::size_t k) {
  if (w.q.size() != 2 || !std::isfinite(w.q[0]) || !std::isfinite(w.q[1]) || !std::isfinite(w.t)) {
    throw core::InputError(o.solution_file, fmt::format("/operations/{}/arms/{}/path/{}", op, arm, k),
                           "render needs picker waypoints with a finite time and two finite coordinates");
  }
  return {w.q[0], w.q[1]};
}

Frame frameOf(const core::Problem& p, const core::Solution& s, const RenderOptions& o) {
  double lo_x = p.table.min.x, lo_y = p.table.min.y, hi_x = p.table.max.x, hi_y = p.table.max.y;
  auto grow = [&](double x, double y, double r) {
    lo_x = std::min(lo_x, x - r);
    lo_y = std::min(lo_y, y - r);
    hi_x = std::max(hi_x, x + r);
    hi_y = std::max(hi_y, y + r);
  };
  for (const core::Arm& a : p.arms) grow(a.home.x, a.home.y, a.radius);
  for (const core::Obstacle& ob : p.obstacles)
    for (const core::Point2& v : ob.polygon) grow(v.x, v.y, 0);
  for (std::size_t i = 0; i < s.operations.size(); ++i) {
    for (int a = 0; a < core::kNumArms; ++a) {
      const auto& path = s.operations[i].arms[static_cast<std::size_t>(a)].path;
      for (std::size_t k = 0; k < path.size(); ++k) {
        const core::Point2 q = waypointAt(path[k], o, i, a, k);
        grow(q.x, q.y, p.arms[static_cast<std::size_t>(a)].radius);
      }
    }
  }
  const double margin = 0.08 * std::max(hi_x - lo_x, hi_y - lo_y);  // room for the home labels
  lo_x -= margin;
  lo_y -= margin;
  hi_x += margin;
  hi_y += margin;
  Frame f;
  f.min_x = lo_x;
  f.max_y = hi_y;
  f.scale = o.width_px / (hi_x - lo_x);
  f.width = o.width_px;
  f.height = (hi_y - lo_y) * f.scale + 84.0;  // room for the legend below
  return f;
}

std::string ringPath(const Frame& f, const geometry::Polygon& ring) {
  std::string d;
  for (std::size_t k = 0; k < ring.size(); ++k) d += (k == 0 ? "M" : " L") + f.pt(ring[k].x(), ring[k].y());
  return d + " Z";
}

// Arc-length midpoint of a polyline (the first point when it does not move).
core::Point2 midpoint(const std::vector<core::Point2>& pts, double& length) {
  length = 0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) length += core::distance(pts[k], pts[k + 1]);
  double half = length / 2;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const double l = core::distance(pts[k], pts[k + 1]);
    if (l > 0 && half <= l) {
      const double u = half / l;
      return {pts[k].x + u * (pts[k + 1].x - pts[k].x), pts[k].y + u * (pts[k + 1].y - pts[k].y)};
    }
    half -= l;
  }
  return pts.front();
}

void checkRenderable(const core::Problem& p, const RenderOptions& o) {
  if (p.domain != core::Domain::kPicker) {
    throw core::InputError(o.solution_file, "", "render draws picker and kuka problems only",
                           std::string(duet::toString(p.domain)));
  }
  if (!(o.width_px > 0) || !std::isfinite(o.width_px)) {
    throw core::InputError("render", "--width", "width must be a positive number of pixels",
                           fmt::format("{}", o.width_px));
  }
}

std::string svgBody(const core::Problem& p, const core::Solution& s, const RenderOptions& o, const Frame& f) {
  std::string svg;
  svg += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"plan\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.2f} {1:.2f}\" font-family=\"sans-serif\" font-size=\"12\">\n",
      f.width, f.height);
  svg += "<title>" + xmlEscape(o.title.empty() ? "duet plan" : o.title) + "</title>\n";
  // Presentation attributes on every element (no CSS), so that every SVG renderer
  // draws the same picture.
  // Table.
  svg += fmt::format(
      "<rect class=\"table\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"#f2f0ea\" "
      "stroke=\"#b8b4a8\"/>\n",
      f.px(p.table.min.x), f.py(p.table.max.y), (p.table.max.x - p.table.min.x) * f.scale,
      (p.table.max.y - p.table.min.y) * f.scale);
  // Grown outlines, one per distinct radius.
  if (!p.obstacles.empty()) {
    std::map<double, std::vector<int>> radii;
    for (int a = 0; a < core::kNumArms; ++a) radii[p.arms[static_cast<std::size_t>(a)].radius].push_back(a);
    const std::vector<geometry::Polygon> polys = scene::obstaclePolygons(p);
    svg += "<g class=\"grown-outlines\">\n";
    for (const auto& [r, arms] : radii) {
      if (r <= 0) continue;
      const geometry::FreeSpace space(polys, r);
      const char* colour = arms.size() == 1 ? kArmColour[arms[0]] : "#777";
      for (const geometry::PolygonWithHoles& region : space.grownRegions()) {
        std::string d = ringPath(f, region.outer);
        for (const geometry::Polygon& hole : region.holes) d += " " + ringPath(f, hole);
        svg += fmt::format(
            "<path class=\"grown\" data-radius=\"{}\" d=\"{}\" fill=\"none\" stroke=\"{}\" "
            "stroke-width=\"1\" stroke-dasharray=\"3 3\"/>\n",
            r, d, colour);
      }
    }
    svg += "</g>\n";
  }
  svg += "<g class=\"obstacles\">\n";
  for (const core::Obstacle& ob : p.obstacles) {
    std::string pts;
    for (const core::Point2& v : ob.polygon) pts += f.pt(v.x, v.y) + " ";
    svg += "<polygon class=\"obstacle\" points=\"" + pts + "\" fill=\"#4a4a4a\"/>\n";
  }
  svg += "</g>\n<g class=\"objects\">\n";
  for (const core::Object& ob : p.objects) {
    const double r = std::max(ob.radius * f.scale, 2.0);
    svg += fmt::format(
        "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#bbb\" "
        "stroke-width=\"1\"/>\n",
        f.px(ob.start.x), f.py(ob.start.y), f.px(ob.goal.x), f.py(ob.goal.y));
    svg +=
        fmt::format("<circle class=\"start\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"#e0a030\"/>\n",
                    f.px(ob.start.x), f.py(ob.start.y), r);
    svg += fmt::format(
        "<circle class=\"goal\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"none\" stroke=\"#2a9d4a\" "
        "stroke-width=\"1.5\"/>\n",
        f.px(ob.goal.x), f.py(ob.goal.y), r);
    svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"10\" fill=\"#555\">{}</text>\n",
                       f.px(ob.start.x) + r + 1, f.py(ob.start.y) - r - 1, xmlEscape(ob.name));
  }
  svg += "</g>\n<g class=\"homes\">\n";
  for (int a = 0; a < core::kNumArms; ++a) {
    const core::Arm& arm = p.arms[static_cast<std::size_t>(a)];
    svg += fmt::format(
        "<circle class=\"home\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"{}\" fill-opacity=\"0.25\" "
        "stroke=\"{}\"/>\n",
        f.px(arm.home.x), f.py(arm.home.y), std::max(arm.radius * f.scale, 3.0), kArmColour[a],
        kArmColour[a]);
    svg +=
        fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"{}\" text-anchor=\"middle\">{} (home)</text>\n",
                    f.px(arm.home.x), f.py(arm.home.y) - std::max(arm.radius * f.scale, 3.0) - 4,
                    kArmColour[a], xmlEscape(arm.name));
  }
  svg += "</g>\n<g class=\"motions\">\n";
  std::string labels;
  for (std::size_t i = 0; i < s.operations.size(); ++i) {
    const core::Operation& op = s.operations[i];
    const char* kind = op.kind == core::OperationKind::kTransfer ? "transfer" : "transit";
    for (int a = 0; a < core::kNumArms; ++a) {
      const auto& path = op.arms[static_cast<std::size_t>(a)].path;
      std::vector<core::Point2> pts;
      for (std::size_t k = 0; k < path.size(); ++k) pts.push_back(waypointAt(path[k], o, i, a, k));
      std::string d;
      for (std::size_t k = 0; k < pts.size(); ++k) d += (k == 0 ? "M" : " L") + f.pt(pts[k].x, pts[k].y);
      if (pts.empty())
        d = "M" +
            f.pt(p.arms[static_cast<std::size_t>(a)].home.x, p.arms[static_cast<std::size_t>(a)].home.y);
      svg += fmt::format(
          "<path class=\"motion arm-{0} {1}\" data-op=\"{2}\" data-arm=\"{0}\" d=\"{3}\" fill=\"none\" "
          "stroke=\"{4}\" stroke-width=\"2\" stroke-linejoin=\"round\" stroke-linecap=\"round\"{5}/>\n",
          a, kind, i, d, kArmColour[a],
          op.kind == core::OperationKind::kTransfer ? "" : " stroke-dasharray=\"6 4\"");
      if (pts.empty()) continue;
      double length = 0;
      const core::Point2 mid = midpoint(pts, length);
      if (length > 0) {
        // A white halo (the same text with a wide white stroke) below the label itself.
        const std::string where = fmt::format(
            "data-op=\"{}\" x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"11\" font-weight=\"bold\" "
            "text-anchor=\"middle\"",
            i, f.px(mid.x), f.py(mid.y) + 4);
        labels += fmt::format(
            "<text class=\"op-halo\" {0} fill=\"#fff\" stroke=\"#fff\" stroke-width=\"3\">{1}</text>"
            "<text class=\"op-label\" {0} fill=\"{2}\">{1}</text>\n",
            where, i, kArmColour[a]);
      }
    }
  }
  svg += "</g>\n<g class=\"op-labels\">\n" + labels + "</g>\n";
  // Legend.
  const double ly = f.height - 68;
  svg += "<g class=\"legend\">\n";
  svg += fmt::format(
      "<text x=\"10\" y=\"{:.2f}\">{}</text>\n", ly,
      xmlEscape(fmt::format("{}method {}, {} space, status {}, {} operations{}",
                            o.title.empty() ? "" : o.title + ": ", s.method, duet::toString(s.space),
                            duet::toString(s.status), s.operations.size(),
                            s.cost ? fmt::format(", cost {:.4f}", *s.cost) : "")));
  for (int a = 0; a < core::kNumArms; ++a) {
    svg += fmt::format(
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"10\" height=\"10\" fill=\"{}\"/>"
        "<text x=\"{:.2f}\" y=\"{:.2f}\" fill=\"{}\">{}</text>\n",
        10.0 + 120 * a, ly + 9, kArmColour[a], 24.0 + 120 * a, ly + 18, kArmColour[a],
        xmlEscape(p.arms[static_cast<std::size_t>(a)].name));
  }
  svg += fmt::format(
      "<text x=\"10\" y=\"{:.2f}\">solid: transfer, dashed: transit, numbers: operation order</text>\n",
      ly + 36);
  svg += fmt::format(
      "<text x=\"10\" y=\"{:.2f}\" fill=\"#555\">filled disc: object start, ring: goal, "
      "dotted: obstacles grown by the arm radius</text>\n",
      ly + 54);
  svg += "</g>\n</svg>\n";
  return svg;
}

}  // namespace

std::string renderPlanSvg(const core::Problem& problem, const core::Solution& solution,
                          const RenderOptions& options) {
  if (problem.domain == core::Domain::kKuka) return detail::renderKukaSvg(problem, solution, options);
  checkRenderable(problem, options);
  const Frame f = frameOf(problem, solution, options);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + svgBody(problem, solution, options, f);
}

std::string renderPlanHtml(const core::Problem& problem, const core::Solution& solution,
                           const RenderOptions& options) {
  if (problem.domain == core::Domain::kKuka) return detail::renderKukaHtml(problem, solution, options);
  checkRenderable(problem, options);
  const Frame f = frameOf(problem, solution, options);
  // Player data, in pixels: per operation its duration and per arm the timed points
  // and the object carried (-1 none); per object its start and goal.
  nlohmann::json ops = nlohmann::json::array();
  for (std::size_t i = 0; i < solution.operations.size(); ++i) {
    const core::Operation& op = solution.operations[i];
    nlohmann::json arms = nlohmann::json::array();
    double duration = 0;
    for (int a = 0; a < core::kNumArms; ++a) {
      const core::ArmMotion& m = op.arms[static_cast<std::size_t>(a)];
      nlohmann::json pts = nlohmann::json::array();
      for (std::size_t k = 0; k < m.path.size(); ++k) {
        const core::Point2 q = waypointAt(m.path[k], options, i, a, k);
        pts.push_back({std::round(m.path[k].t * 1e6) / 1e6, std::round(f.px(q.x) * 100) / 100,
                       std::round(f.py(q.y) * 100) / 100});
        duration = std::max(duration, m.path[k].t);
      }
      arms.push_back({{"object", op.kind == core::OperationKind::kTransfer ? m.object : -1}, {"pts", pts}});
    }
    ops.push_back({{"duration", duration}, {"arms", arms}});
  }
  nlohmann::json objects = nlohmann::json::array();
  for (const core::Object& ob : problem.objects) {
    objects.push_back({{"start", {f.px(ob.start.x), f.py(ob.start.y)}},
                       {"goal", {f.px(ob.goal.x), f.py(ob.goal.y)}},
                       {"r", std::max(ob.radius * f.scale, 2.0)}});
  }
  nlohmann::json homes = nlohmann::json::array();
  for (const core::Arm& a : problem.arms) {
    homes.push_back({{"p", {f.px(a.home.x), f.py(a.home.y)}}, {"r", std::max(a.radius * f.scale, 3.0)}});
  }
  // A smoothed plan (Solution::schedule): per arm, per operation, the re-timed points with
  // times from the start of the plan; the player shows this timeline by default and the
  // synchronous one on request, for comparison.
  nlohmann::json sched = nullptr;
  if (solution.schedule && solution.schedule->arms[0].size() == solution.operations.size() &&
      solution.schedule->arms[1].size() == solution.operations.size()) {
    sched = nlohmann::json::array();
    for (int a = 0; a < core::kNumArms; ++a) {
      nlohmann::json per_op = nlohmann::json::array();
      const auto& timeline = solution.schedule->arms[static_cast<std::size_t>(a)];
      for (std::size_t i = 0; i < timeline.size(); ++i) {
        nlohmann::json pts = nlohmann::json::array();
        for (std::size_t k = 0; k < timeline[i].size(); ++k) {
          const core::Point2 q = waypointAt(timeline[i][k], options, i, a, k);
          pts.push_back({std::round(timeline[i][k].t * 1e6) / 1e6, std::round(f.px(q.x) * 100) / 100,
                         std::round(f.py(q.y) * 100) / 100});
        }
        per_op.push_back(pts);
      }
      sched.push_back(per_op);
    }
  }
  const nlohmann::json data = {{"ops", ops},
                               {"sched", sched},
                               {"objects", objects},
                               {"homes", homes},
                               {"colours", {kArmColour[0], kArmColour[1]}}};
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
          xmlEscape(options.title.empty() ? "duet plan" : options.title) + "</title>\n";
  html +=
      "<style>body{font-family:sans-serif;margin:12px}#controls{margin:6px 0}#controls "
      "*{vertical-align:middle}"
      "#scrub{width:420px}</style>\n</head>\n<body>\n";
  html +=
      "<div id=\"controls\"><button id=\"play\">Play</button> <input id=\"scrub\" type=\"range\" min=\"0\" "
      "max=\"1000\" value=\"0\" step=\"1\"> speed <select "
      "id=\"speed\"><option>0.25</option><option>0.5</option>"
      "<option selected>1</option><option>2</option><option>4</option></select> <select id=\"timeline\" "
      "title=\"timeline\"><option value=\"smoothed\">smoothed</option><option "
      "value=\"synchronous\">synchronous</option></select> <span "
      "id=\"status\"></span></div>\n";
  html += svgBody(problem, solution, options, f);
  // The JSON goes into a script element: "</" must not appear in it.
  std::string json = data.dump();
  for (std::size_t k = json.find("</"); k != std::string::npos; k = json.find("</", k))
    json.replace(k, 2, "<\\/");
  html += "<script>\nconst DATA = " + json + ";\n";
  html += R"JS((function () {
  const NS = 'http://www.w3.org/2000/svg';
  const svg = document.getElementById('plan');
  const layer = document.createElementNS(NS, 'g');
  svg.appendChild(layer);
  const circle = (r, fill, stroke) => {
    const c = document.createElementNS(NS, 'circle');
    c.setAttribute('r', r); c.setAttribute('fill', fill);
    if (stroke) { c.setAttribute('stroke', stroke); c.setAttribute('stroke-width', 1.5); }
    layer.appendChild(c); return c;
  };
  const objs = DATA.objects.map(o => circle(o.r, '#e0a030', '#7a5410'));
  const arms = DATA.homes.map((h, a) => { const c = circle(h.r, DATA.colours[a], '#000'); c.setAttribute('fill-opacity', 0.55); return c; });
  const starts = []; let syncTotal = 0;
  DATA.ops.forEach(op => { starts.push(syncTotal); syncTotal += op.duration; });
  const timeline = document.getElementById('timeline');
  if (!DATA.sched) timeline.style.display = 'none';
  const smoothed = () => DATA.sched && timeline.value === 'smoothed';
  let schedTotal = 0;
  if (DATA.sched) DATA.sched.forEach(ops => ops.forEach(p => { if (p.length) schedTotal = Math.max(schedTotal, p[p.length - 1][0]); }));
  let total = DATA.sched ? schedTotal : syncTotal;
  // Smoothed timeline: the operation arm a is in at plan time t (the first whose end is at or after t).
  const schedOp = (a, t) => {
    const ops = DATA.sched[a];
    for (let i = 0; i < ops.length; ++i) { const p = ops[i]; if (p.length && t <= p[p.length - 1][0]) return i; }
    return ops.length - 1;
  };
  const objectOp = DATA.objects.map(() => -1);
  DATA.ops.forEach((op, i) => op.arms.forEach(a => { if (a.object >= 0) objectOp[a.object] = i; }));
  const at = (pts, t) => {
    if (pts.length === 0) return null;
    if (t <= pts[0][0]) return [pts[0][1], pts[0][2]];
    for (let k = 0; k + 1 < pts.length; ++k) {
      const [t0, x0, y0] = pts[k], [t1, x1, y1] = pts[k + 1];
      if (t <= t1) { const u = t1 > t0 ? (t - t0) / (t1 - t0) : 1; return [x0 + u * (x1 - x0), y0 + u * (y1 - y0)]; }
    }
    const l = pts[pts.length - 1]; return [l[1], l[2]];
  };
  const motions = Array.from(svg.querySelectorAll('.motion, .op-label, .op-halo'));
  const status = document.getElementById('status');
  const scrub = document.getElementById('scrub');
  let time = 0, playing = false, last = null, current = -2;
  const drawSmoothed = () => {
    const opOf = DATA.homes.map((h, a) => schedOp(a, time));
    DATA.homes.forEach((h, a) => {
      const q = DATA.ops.length ? at(DATA.sched[a][opOf[a]], time) : null;
      const p = q || h.p;
      arms[a].setAttribute('cx', p[0]); arms[a].setAttribute('cy', p[1]);
    });
    DATA.objects.forEach((o, k) => {
      const j = objectOp[k];
      let p = o.start;
      if (j >= 0) DATA.ops[j].arms.forEach((arm, a) => {
        if (arm.object !== k) return;
        const pts = DATA.sched[a][j];
        if (time > pts[pts.length - 1][0]) p = o.goal;
        else if (time >= pts[0][0]) p = at(pts, time) || p;
      });
      objs[k].setAttribute('cx', p[0]); objs[k].setAttribute('cy', p[1]);
    });
    motions.forEach(m => { const n = Number(m.dataset.op); m.setAttribute('opacity', n === opOf[0] || n === opOf[1] ? 1 : 0.25); });
    current = -2;
    status.textContent = `smoothed: operations ${opOf[0]} / ${opOf[1]} of ${DATA.ops.length}, t = ${time.toFixed(3)} / ${total.toFixed(3)} s (synchronous ${syncTotal.toFixed(3)} s)`;
    if (!scrub.matches(':active')) scrub.value = total > 0 ? Math.round(1000 * time / total) : 0;
  };
  const draw = () => {
    if (smoothed()) { drawSmoothed(); return; }
    let i = 0;
    while (i + 1 < DATA.ops.length && time >= starts[i + 1]) ++i;
    const local = DATA.ops.length ? time - starts[i] : 0;
    DATA.homes.forEach((h, a) => {
      let p = h.p;
      if (DATA.ops.length) { const q = at(DATA.ops[i].arms[a].pts, local); if (q) p = q; }
      arms[a].setAttribute('cx', p[0]); arms[a].setAttribute('cy', p[1]);
    });
    DATA.objects.forEach((o, k) => {
      const j = objectOp[k];
      let p = o.start;
      if (j >= 0 && i > j) p = o.goal;
      else if (j === i) DATA.ops[i].arms.forEach(a => { if (a.object === k) p = at(a.pts, local) || p; });
      objs[k].setAttribute('cx', p[0]); objs[k].setAttribute('cy', p[1]);
    });
    if (i !== current) {
      current = i;
      motions.forEach(m => m.setAttribute('opacity', Number(m.dataset.op) === i ? 1 : 0.25));
    }
    status.textContent = DATA.ops.length ? `operation ${i} of ${DATA.ops.length}, t = ${time.toFixed(3)} / ${total.toFixed(3)} s` : 'no operations';
    if (!scrub.matches(':active')) scrub.value = total > 0 ? Math.round(1000 * time / total) : 0;
  };
  const tick = now => {
    if (!playing) return;
    if (last !== null) time += (now - last) / 1000 * Number(document.getElementById('speed').value);
    last = now;
    if (time >= total) { time = total; playing = false; document.getElementById('play').textContent = 'Play'; }
    draw();
    if (playing) requestAnimationFrame(tick);
  };
  document.getElementById('play').addEventListener('click', () => {
    playing = !playing;
    document.getElementById('play').textContent = playing ? 'Pause' : 'Play';
    if (playing) { if (time >= total) time = 0; last = null; requestAnimationFrame(tick); }
  });
  scrub.addEventListener('input', () => { time = total * Number(scrub.value) / 1000; draw(); });
  timeline.addEventListener('change', () => { total = smoothed() ? schedTotal : syncTotal; time = Math.min(time, total); draw(); });
  draw();
})();
</script>
</body>
</html>
)JS";
  return html;
}

}  // namespace duet
