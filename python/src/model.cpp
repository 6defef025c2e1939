// duet's Python module: the problem model, solutions, the checker's report, files and
// the instance generators (facade/io.h).
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <sstream>

#include "bindings.h"
#include "duet/core/errors.h"
#include "duet/core/io.h"

namespace duet::python {
namespace {

using core::Arm;
using core::Block;
using core::Box2;
using core::Costs;
using core::Object;
using core::Obstacle;
using core::Operation;
using core::Pose;
using core::Problem;
using core::Solution;

std::string fmtNumber(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// A Pose, or a sequence (x, y), (x, y, z) or (x, y, z, yaw).
Pose toPose(const py::handle& h) {
  if (py::isinstance<Pose>(h)) return h.cast<Pose>();
  const std::vector<double> v = toDoubles(h);
  if (v.size() < 2 || v.size() > 4) throw py::value_error("a pose is a Pose or (x, y[, z[, yaw]])");
  Pose p;
  p.x = v[0];
  p.y = v[1];
  if (v.size() > 2) p.z = v[2];
  if (v.size() > 3) p.yaw = v[3];
  return p;
}

core::Point2 toPoint2(const py::handle& h) {
  const std::vector<double> v = toDoubles(h);
  if (v.size() != 2) throw py::value_error("a point is (x, y)");
  return {v[0], v[1]};
}

// A Box2, or ((min x, min y), (max x, max y)).
Box2 toBox(const py::handle& h) {
  if (py::isinstance<Box2>(h)) return h.cast<Box2>();
  py::sequence s = py::reinterpret_borrow<py::sequence>(h);
  if (s.size() != 2) throw py::value_error("a box is Box2 or ((min x, min y), (max x, max y))");
  return Box2{toPoint2(s[0]), toPoint2(s[1])};
}

std::array<double, 3> toSize(const py::handle& h) {
  const std::vector<double> v = toDoubles(h);
  if (v.size() != 3) throw py::value_error("a size is (sx, sy, sz)");
  return {v[0], v[1], v[2]};
}

core::Domain toDomain(const std::string& name) {
  if (name == "picker") return core::Domain::kPicker;
  if (name == "kuka") return core::Domain::kKuka;
  throw core::InputError("<problem>", "/domain", "domain must be picker or kuka", name);
}

py::array_t<double> polygonArray(const std::vector<core::Point2>& poly) {
  py::array_t<double> a({static_cast<py::ssize_t>(poly.size()), py::ssize_t{2}});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    r(static_cast<py::ssize_t>(i), 0) = poly[i].x;
    r(static_cast<py::ssize_t>(i), 1) = poly[i].y;
  }
  return a;
}

std::vector<core::Point2> toPolygon(const py::handle& h) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 2 || a.shape(1) != 2)
    throw py::value_error("a polygon is a (k, 2) array of vertices");
  std::vector<core::Point2> out;
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.push_back({r(i, 0), r(i, 1)});
  return out;
}

// A path as a (k, 1 + dim) array: column 0 the times, then the configuration.
py::array_t<double> pathArray(const std::vector<core::Waypoint>& path) {
  const std::size_t dim = path.empty() ? 0 : path.front().q.size();
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), static_cast<py::ssize_t>(1 + dim)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].q.size() != dim) throw py::value_error("waypoints of different dimensions");
    const auto k = static_cast<py::ssize_t>(i);
    r(k, 0) = path[i].t;
    for (std::size_t j = 0; j < dim; ++j) r(k, static_cast<py::ssize_t>(1 + j)) = path[i].q[j];
  }
  return a;
}

std::vector<core::Waypoint> toPath(const py::handle& h) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 2 || a.shape(1) < 2)
    throw py::value_error("a path is a (k, 1 + dim) array of waypoints (t, q...)");
  std::vector<core::Waypoint> out(static_cast<std::size_t>(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    auto& w = out[static_cast<std::size_t>(i)];
    w.t = r(i, 0);
    for (py::ssize_t j = 1; j < a.shape(1); ++j) w.q.push_back(r(i, j));
  }
  return out;
}

py::list transfersOf(const core::Plan& plan) {
  py::list out;
  for (const core::Transfer& t : plan.transfers) {
    auto side = [&](int k) -> py::object {
      const int o = t.object[static_cast<std::size_t>(k)];
      return o == core::kIdle ? py::object(py::none()) : py::object(py::int_(o));
    };
    out.append(py::make_tuple(side(0), side(1)));
  }
  return out;
}

template <typename T>
void bindList(py::module_& m, const char* name) {
  py::bind_vector<std::vector<T>>(m, name, py::module_local(false));
  py::implicitly_convertible<py::list, std::vector<T>>();
  py::implicitly_convertible<py::tuple, std::vector<T>>();
}

}  // namespace

// Shared with solve.cpp.
py::list planTransfers(const core::Plan& plan) { return transfersOf(plan); }

void bindModel(py::module_& m) {
  py::class_<Pose>(m, "Pose",
                   "A pose: x, y (metres, table frame), z (Kuka; 0 in the plane), yaw (radians or None).")
      .def(py::init([](double x, double y, double z, std::optional<double> yaw) {
             Pose p;
             p.x = x;
             p.y = y;
             p.z = z;
             p.yaw = yaw;
             return p;
           }),
           py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("z") = 0.0, py::arg("yaw") = py::none())
      .def_readwrite("x", &Pose::x)
      .def_readwrite("y", &Pose::y)
      .def_readwrite("z", &Pose::z)
      .def_readwrite("yaw", &Pose::yaw)
      .def("__eq__", [](const Pose& a, const Pose& b) { return a == b; })
      .def("__repr__", [](const Pose& p) {
        std::string s = "Pose(" + fmtNumber(p.x) + ", " + fmtNumber(p.y);
        if (p.z != 0.0) s += ", z=" + fmtNumber(p.z);
        if (p.yaw) s += ", yaw=" + fmtNumber(*p.yaw);
        return s + ")";
      });

  py::class_<Box2>(m, "Box2", "An axis-aligned rectangle: min = (x, y), max = (x, y), metres.")
      .def(py::init([](py::handle lo, py::handle hi) {
             return Box2{toPoint2(lo), toPoint2(hi)};
           }),
           py::arg("min"), py::arg("max"))
      .def_property(
          "min", [](const Box2& b) { return py::make_tuple(b.min.x, b.min.y); },
          [](Box2& b, py::handle v) { b.min = toPoint2(v); })
      .def_property(
          "max", [](const Box2& b) { return py::make_tuple(b.max.x, b.max.y); },
          [](Box2& b, py::handle v) { b.max = toPoint2(v); })
      .def("__repr__", [](const Box2& b) {
        return "Box2((" + fmtNumber(b.min.x) + ", " + fmtNumber(b.min.y) + "), (" + fmtNumber(b.max.x) +
               ", " + fmtNumber(b.max.y) + "))";
      });

  py::class_<Costs>(m, "Costs", "Cost coefficients of paper Eq. 4: per_unit (per metre / radian), pick_drop.")
      .def(py::init([](double per_unit, double pick_drop) {
             return Costs{per_unit, pick_drop};
           }),
           py::arg("per_unit") = 1.0, py::arg("pick_drop") = 0.0)
      .def_readwrite("per_unit", &Costs::per_unit)
      .def_readwrite("pick_drop", &Costs::pick_drop)
      .def("__repr__", [](const Costs& c) {
        return "Costs(per_unit=" + fmtNumber(c.per_unit) + ", pick_drop=" + fmtNumber(c.pick_drop) + ")";
      });

  py::class_<Arm>(m, "Arm",
                  "One arm. Picker: a disc of `radius` homed at `home`; `reach` a Box2 or None (everywhere). "
                  "Kuka: `base` pose, `home_joints` (7 radians), `home` the tool point there.")
      .def(py::init([](std::string name, py::handle home, double radius, py::handle reach, py::handle base,
                       std::vector<double> home_joints) {
             Arm a = Arm::picker(std::move(name), toPose(home), radius);
             if (!reach.is_none()) a.reach.box = toBox(reach);
             if (!base.is_none()) a.base = toPose(base);
             a.home_joints = std::move(home_joints);
             return a;
           }),
           py::arg("name"), py::arg("home"), py::arg("radius") = 0.0, py::arg("reach") = py::none(),
           py::arg("base") = py::none(), py::arg("home_joints") = std::vector<double>{})
      .def_readwrite("name", &Arm::name)
      .def_property(
          "home", [](Arm& a) -> Pose& { return a.home; }, [](Arm& a, py::handle v) { a.home = toPose(v); },
          py::return_value_policy::reference_internal)
      .def_readwrite("radius", &Arm::radius)
      .def_property(
          "reach",
          [](const Arm& a) -> py::object { return a.reach.box ? py::cast(*a.reach.box) : py::none(); },
          [](Arm& a, py::handle v) {
            if (v.is_none())
              a.reach.box.reset();
            else
              a.reach.box = toBox(v);
          })
      .def_property(
          "base", [](Arm& a) -> Pose& { return a.base; }, [](Arm& a, py::handle v) { a.base = toPose(v); },
          py::return_value_policy::reference_internal)
      .def_readwrite("home_joints", &Arm::home_joints)
      .def("__repr__", [](const Arm& a) {
        return "Arm('" + a.name + "', home=(" + fmtNumber(a.home.x) + ", " + fmtNumber(a.home.y) +
               "), radius=" + fmtNumber(a.radius) + ")";
      });

  py::class_<Object>(
      m, "Object",
      "An object moved once from `start` to `goal`; `radius` of its footprint; Kuka: cuboid `size`.")
      .def(py::init([](std::string name, py::handle start, py::handle goal, double radius, py::handle size) {
             Object o = Object::picker(std::move(name), toPose(start), toPose(goal), radius);
             o.size = toSize(size);
             return o;
           }),
           py::arg("name"), py::arg("start"), py::arg("goal"), py::arg("radius") = 0.0,
           py::arg("size") = py::make_tuple(0.0, 0.0, 0.0))
      .def_readwrite("name", &Object::name)
      .def_property(
          "start", [](Object& o) -> Pose& { return o.start; },
          [](Object& o, py::handle v) { o.start = toPose(v); }, py::return_value_policy::reference_internal)
      .def_property(
          "goal", [](Object& o) -> Pose& { return o.goal; },
          [](Object& o, py::handle v) { o.goal = toPose(v); }, py::return_value_policy::reference_internal)
      .def_readwrite("radius", &Object::radius)
      .def_property(
          "size", [](const Object& o) { return py::make_tuple(o.size[0], o.size[1], o.size[2]); },
          [](Object& o, py::handle v) { o.size = toSize(v); })
      .def("__repr__", [](const Object& o) {
        return "Object('" + o.name + "', start=(" + fmtNumber(o.start.x) + ", " + fmtNumber(o.start.y) +
               "), goal=(" + fmtNumber(o.goal.x) + ", " + fmtNumber(o.goal.y) +
               "), radius=" + fmtNumber(o.radius) + ")";
      });

  py::class_<Obstacle>(m, "Obstacle",
                       "A static polygonal obstacle (picker): `polygon` a (k, 2) array of vertices.")
      .def(py::init([](py::handle polygon) { return Obstacle{toPolygon(polygon)}; }), py::arg("polygon"))
      .def_property(
          "polygon", [](const Obstacle& o) { return polygonArray(o.polygon); },
          [](Obstacle& o, py::handle v) { o.polygon = toPolygon(v); })
      .def("__repr__",
           [](const Obstacle& o) { return "Obstacle(" + std::to_string(o.polygon.size()) + " vertices)"; });

  py::class_<Block>(m, "Block", "A cuboid obstacle (Kuka): centre pose and size (sx, sy, sz), metres.")
      .def(py::init([](py::handle centre, py::handle size) {
             return Block{toPose(centre), toSize(size)};
           }),
           py::arg("centre"), py::arg("size"))
      .def_property(
          "centre", [](Block& b) -> Pose& { return b.centre; },
          [](Block& b, py::handle v) { b.centre = toPose(v); }, py::return_value_policy::reference_internal)
      .def_property(
          "size", [](const Block& b) { return py::make_tuple(b.size[0], b.size[1], b.size[2]); },
          [](Block& b, py::handle v) { b.size = toSize(v); });

  bindList<Arm>(m, "ArmList");
  bindList<Object>(m, "ObjectList");
  bindList<Obstacle>(m, "ObstacleList");
  bindList<Block>(m, "BlockList");

  py::class_<Problem>(
      m, "Problem",
      "A two-arm rearrangement problem (duet.problem/1): domain ('picker' or 'kuka'), table, two "
      "arms, objects, obstacles (picker), blocks (kuka), cost. Lists have reference semantics.")
      .def(py::init([](const std::string& domain, py::handle table, std::vector<Arm> arms,
                       std::vector<Object> objects, std::vector<Obstacle> obstacles,
                       std::vector<Block> blocks, std::optional<Costs> cost) {
             Problem p;
             p.domain = toDomain(domain);
             if (!table.is_none()) p.table = toBox(table);
             p.arms = std::move(arms);
             p.objects = std::move(objects);
             p.obstacles = std::move(obstacles);
             p.blocks = std::move(blocks);
             if (cost) p.cost = *cost;
             return p;
           }),
           py::arg("domain") = "picker", py::arg("table") = py::none(), py::arg("arms") = std::vector<Arm>{},
           py::arg("objects") = std::vector<Object>{}, py::arg("obstacles") = std::vector<Obstacle>{},
           py::arg("blocks") = std::vector<Block>{}, py::arg("cost") = py::none())
      .def_property(
          "domain", [](const Problem& p) { return std::string(duet::toString(p.domain)); },
          [](Problem& p, const std::string& d) { p.domain = toDomain(d); })
      .def_property(
          "table", [](Problem& p) -> Box2& { return p.table; },
          [](Problem& p, py::handle v) { p.table = toBox(v); }, py::return_value_policy::reference_internal)
      .def_readwrite("arms", &Problem::arms)
      .def_readwrite("objects", &Problem::objects)
      .def_readwrite("obstacles", &Problem::obstacles)
      .def_readwrite("blocks", &Problem::blocks)
      .def_readwrite("cost", &Problem::cost)
      .def_property_readonly("num_objects", &Problem::numObjects)
      .def("object_index", &Problem::objectIndex, py::arg("name"), "Index of the object named `name`, or -1.")
      .def(
          "validated",
          [](const Problem& p, const std::string& name) { return duet::validateProblem(p, name); },
          py::arg("name") = "<problem>",
          "The problem validated as read_problem validates a file (raises duet.InputError naming the field).")
      .def("to_json", &core::formatProblem, "The canonical duet.problem/1 text.")
      .def("copy", [](const Problem& p) { return p; })
      .def("__copy__", [](const Problem& p) { return p; })
      .def("__deepcopy__", [](const Problem& p, py::handle) { return p; })
      .def("__repr__", [](const Problem& p) {
        return "Problem(" + std::string(duet::toString(p.domain)) + ", " +
               std::to_string(p.objects.size()) + " objects, " +
               std::to_string(p.obstacles.size() + p.blocks.size()) + " obstacles)";
      });

  // ---- solutions -------------------------------------------------------------------------
  py::class_<core::ArmMotion>(
      m, "ArmMotion",
      "One arm's part of one operation: `object` carried (index, None when idle or in a "
      "transit) and `path`, a (k, 1 + dim) array of waypoints (t, q...).")
      .def_property(
          "object",
          [](const core::ArmMotion& a) -> py::object {
            return a.object == core::kIdle ? py::object(py::none()) : py::object(py::int_(a.object));
          },
          [](core::ArmMotion& a, std::optional<int> o) { a.object = o ? *o : core::kIdle; })
      .def_property(
          "path", [](const core::ArmMotion& a) { return pathArray(a.path); },
          [](core::ArmMotion& a, py::handle v) { a.path = toPath(v); });

  py::class_<Operation>(m, "Operation", "A transit or a transfer: kind, recorded cost, arms (two ArmMotion).")
      .def_property_readonly("kind",
                             [](const Operation& o) { return std::string(duet::toString(o.kind)); })
      .def_readwrite("cost", &Operation::cost)
      .def_property_readonly("arms", [](py::object self) {
        Operation& o = self.cast<Operation&>();
        return py::make_tuple(py::cast(&o.arms[0], py::return_value_policy::reference_internal, self),
                              py::cast(&o.arms[1], py::return_value_policy::reference_internal, self));
      });
  bindList<Operation>(m, "OperationList");

  py::class_<Solution>(
      m, "Solution",
      "A plan made concrete (duet.solution/1): operations with timed paths, costs, statistics.")
      .def_readwrite("method", &Solution::method)
      .def_property_readonly("space",
                             [](const Solution& s) { return std::string(duet::toString(s.space)); })
      .def_property_readonly("status", [](const Solution& s) { return statusName(s.status); })
      .def_property(
          "cost", [](const Solution& s) { return floatOrNone(s.cost.has_value(), s.cost.value_or(0.0)); },
          [](Solution& s, std::optional<double> c) { s.cost = c; })
      .def_readwrite("operations", &Solution::operations)
      .def_property_readonly("stats",
                             [](const Solution& s) {
                               py::dict d;
                               for (const auto& [k, v] : s.stats) d[py::str(k)] = v;
                               return d;
                             })
      .def_property_readonly(
          "transfers", [](const Solution& s) { return transfersOf(core::planOf(s)); },
          "The plan: one (left object, right object) per transfer, None for an idle arm.")
      .def("to_json", &core::formatSolution, py::arg("problem"), "The canonical duet.solution/1 text.")
      .def("copy", [](const Solution& s) { return s; })
      .def("__repr__", [](const Solution& s) {
        return "Solution(" + s.method + ", " + statusName(s.status) + ", " +
               std::to_string(s.operations.size()) + " operations)";
      });

  // ---- the checker's report --------------------------------------------------------------
  py::class_<check::Violation>(m, "Violation", "A broken rule: rule, operation (index or None), message.")
      .def_readonly("rule", &check::Violation::rule)
      .def_property_readonly("operation",
                             [](const check::Violation& v) -> py::object {
                               return v.operation < 0 ? py::object(py::none())
                                                      : py::object(py::int_(v.operation));
                             })
      .def_readonly("message", &check::Violation::message)
      .def("__repr__", [](const check::Violation& v) {
        return "Violation([" + v.rule + "], operation " + std::to_string(v.operation) + ": " + v.message +
               ")";
      });
  py::class_<check::CheckReport>(m, "CheckReport", "The plan checker's verdict: valid, violations, notes.")
      .def_property_readonly("valid", &check::CheckReport::valid)
      .def_readonly("violations", &check::CheckReport::violations)
      .def_readonly("notes", &check::CheckReport::notes)
      .def("__repr__", [](const check::CheckReport& r) {
        return r.valid() ? std::string("CheckReport(valid)")
                         : "CheckReport(" + std::to_string(r.violations.size()) + " violations, first [" +
                               r.violations.front().rule + "])";
      });

  // ---- files and generators --------------------------------------------------------------
  m.def("read_problem", &duet::readProblem, py::arg("path"),
        "Read and validate a problem file (duet.problem/1).");
  m.def("write_problem", &duet::writeProblem, py::arg("path"), py::arg("problem"),
        "Write a problem file atomically.");
  m.def("read_solution", &duet::readSolution, py::arg("path"), py::arg("problem"),
        "Read a solution file of `problem`.");
  m.def("write_solution", &duet::writeSolution, py::arg("path"), py::arg("solution"), py::arg("problem"),
        "Write a solution file (with its paths) atomically.");
  m.def(
      "problem_from_json",
      [](const std::string& text, const std::string& name) {
        return duet::validateProblem(core::parseProblem(text, name), name);
      },
      py::arg("text"), py::arg("name") = "<problem>", "Parse and validate duet.problem/1 text.");
  m.def(
      "solution_from_json",
      [](const std::string& text, const Problem& problem, const std::string& name) {
        return core::parseSolution(text, problem, name);
      },
      py::arg("text"), py::arg("problem"), py::arg("name") = "<solution>", "Parse duet.solution/1 text.");

  m.def(
      "generate_picker",
      [](int objects, std::uint64_t seed, double arm_radius, double object_radius, int obstacles,
         double table_width, double table_height, double per_unit, double pick_drop, bool split_reach) {
        core::PickerGeneratorOptions o;
        o.objects = objects;
        o.seed = seed;
        o.arm_radius = arm_radius;
        o.object_radius = object_radius;
        o.obstacles = obstacles;
        o.table_width = table_width;
        o.table_height = table_height;
        o.per_unit = per_unit;
        o.pick_drop = pick_drop;
        o.split_reach = split_reach;
        py::gil_scoped_release release;
        return duet::generatePicker(o);
      },
      py::arg("objects") = 6, py::arg("seed") = 1, py::arg("arm_radius") = 0.02,
      py::arg("object_radius") = 0.01, py::arg("obstacles") = 0, py::arg("table_width") = 1.0,
      py::arg("table_height") = 1.0, py::arg("per_unit") = 1.0, py::arg("pick_drop") = 0.0,
      py::arg("split_reach") = false,
      "A random monotone picker instance (`duet generate picker`; the same seed gives the same problem).");
  m.def(
      "generate_kuka",
      [](int objects, std::uint64_t seed, py::handle object_size, int blocks, double base_distance,
         double reach_inner, double reach_outer, std::optional<std::vector<double>> home_joints,
         double per_unit, double pick_drop) {
        core::KukaGeneratorOptions o;
        o.objects = objects;
        o.seed = seed;
        o.object_size = toSize(object_size);
        o.blocks = blocks;
        o.base_distance = base_distance;
        o.reach_inner = reach_inner;
        o.reach_outer = reach_outer;
        if (home_joints) {
          if (home_joints->size() != o.home_joints.size()) throw py::value_error("home_joints has 7 angles");
          std::copy(home_joints->begin(), home_joints->end(), o.home_joints.begin());
        }
        o.per_unit = per_unit;
        o.pick_drop = pick_drop;
        py::gil_scoped_release release;
        return duet::generateKuka(o);
      },
      py::arg("objects") = 4, py::arg("seed") = 1, py::arg("object_size") = py::make_tuple(0.05, 0.05, 0.10),
      py::arg("blocks") = 0, py::arg("base_distance") = 1.1, py::arg("reach_inner") = 0.40,
      py::arg("reach_outer") = 0.70, py::arg("home_joints") = py::none(), py::arg("per_unit") = 1.0,
      py::arg("pick_drop") = 0.0, "A random monotone Kuka instance (`duet generate kuka`).");
}

}  // namespace duet::python
