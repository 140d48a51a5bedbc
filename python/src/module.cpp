// The Python module `dynlab`: the lecture's Robotics Toolbox functions over dynlab's lib, with the
// toolbox's names and NumPy arrays in and out. Each function is bound twice, as
// dynlab.rne(p560, q, qd, qdd) and as p560.rne(q, qd, qdd), like the toolbox's two spellings.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "dynlab/cli/format.hpp"
#include "dynlab/dynamics/cartesian_inertia.hpp"
#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/forward_dynamics.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/diagnostics.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/version.hpp"
#include "joint_arrays.hpp"
#include "robot_handle.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dynlab::python {

namespace {

constexpr const char* module_doc = R"(dynlab: the dynamics of Lecture 14 with the Robotics Toolbox's names.

    import dynlab, numpy as np
    p560 = dynlab.load_robot("puma560")     # or a robot XML / URDF path, with base= and tip=
    qn = p560.configuration("qn")
    dynlab.rne(p560, qn, np.zeros(6), np.zeros(6))   # also p560.rne(qn, qz, qz)

Joint vectors are 1-D arrays of n values; a trajectory is a 2-D array with one row per sample.
Bad input raises ValueError with the one-line message the dynlab calculator prints.

Conventions are the MATLAB Robotics Toolbox's, which the lecture uses. The one that differs from
the Python toolbox (robotics-toolbox-python): gravity [0 0 9.81] (robot.gravity, and the gravity=
argument) is the acceleration the base must have to cancel gravity, i.e. the base's upward
acceleration, not the gravitational acceleration [0 0 -9.81]. Friction and motor inertia are
referred through the gear ratio and included by rne, as the toolbox does; payload(m, p) replaces
the last link's mass and centre of mass.)";

RneOptions rne_options(const std::optional<Vec3>& gravity, const std::optional<Vec6>& fext) {
  RneOptions options;
  options.gravity = gravity;
  if (fext) options.fext = *fext;
  return options;
}

/// rne for one sample (1-D q, qd, qdd) or a trajectory (2-D, one row per sample); with
/// base_wrench=True also the wrench the base exerts on link 1, as the toolbox's [Q, Wb].
py::object rne_any(const RobotHandle& r, const Array& q, const Array& qd, const Array& qdd,
                   const std::optional<Vec3>& gravity, const std::optional<Vec6>& fext, bool base_wrench) {
  const RneOptions options = rne_options(gravity, fext);
  if (q.ndim() == 2) {
    MatX W;
    const MatX tau = rne_trajectory(r.model(), rows_of(q, "q"), rows_of(qd, "qd"), rows_of(qdd, "qdd"),
                                    options, base_wrench ? &W : nullptr);
    return base_wrench ? py::object(py::make_tuple(tau, W)) : py::cast(tau);
  }
  NewtonEulerData data;
  rne(r.model(), vector_of(q, "q"), vector_of(qd, "qd"), vector_of(qdd, "qdd"), options, data);
  const VecX tau = data.tau;
  return base_wrench ? py::object(py::make_tuple(tau, Vec6(data.base_wrench))) : py::cast(tau);
}

/// The toolbox's display of an assignment ("Q =\n\n   0  31.6399 ...") through dynlab's number
/// policy: a 1-D array prints as one row.
std::string display(const std::string& name, const Array& value) {
  if (value.ndim() == 0) return cli::toolbox_assignment(name, MatX::Constant(1, 1, *value.data()));
  const MatX m = value.ndim() == 1 ? MatX(vector_of(value, name).transpose()) : rows_of(value, name);
  return cli::toolbox_assignment(name, m);
}

Mat4 fkine_matrix(const RobotHandle& r, const VecX& q) { return fkine(r.model(), q).matrix(); }

VecX link_masses(const RobotHandle& r) {
  VecX m(r.model().n());
  for (int i = 0; i < r.model().n(); ++i) m(i) = r.model().body(i).m;
  return m;
}

/// The toolbox functions taking the robot first, bound as module functions (robot: the argument
/// annotation of the first parameter) and as methods (none: it is self).
template <class Target, class... Robot>
void bind_toolbox_functions(Target& target, const Robot&... robot) {
  target.def("rne", &rne_any, "Joint torques by recursive Newton-Euler (toolbox rne).", robot..., "q"_a, "qd"_a,
             "qdd"_a, py::kw_only(), "gravity"_a = py::none(), "fext"_a = py::none(), "base_wrench"_a = false);
  target.def("inertia", [](const RobotHandle& r, const VecX& q) { return inertia(r.model(), q); },
             "Joint-space inertia matrix M(q), motor inertia included.", robot..., "q"_a);
  target.def("coriolis", [](const RobotHandle& r, const VecX& q, const VecX& qd) { return coriolis(r.model(), q, qd); },
             "Coriolis/centripetal matrix C(q, qd).", robot..., "q"_a, "qd"_a);
  target.def("gravload",
             [](const RobotHandle& r, const VecX& q, const std::optional<Vec3>& gravity) { return gravload(r.model(), q, gravity); },
             "Gravity torque G(q).", robot..., "q"_a, py::kw_only(), "gravity"_a = py::none());
  target.def("friction", [](const RobotHandle& r, const VecX& qd) { return friction(r.model(), qd); },
             "Joint friction torque (viscous and Coulomb, through the gear ratio).", robot..., "qd"_a);
  target.def("accel",
             [](const RobotHandle& r, const VecX& q, const VecX& qd, const VecX& tau, const std::optional<Vec3>& gravity) {
               return accel(r.model(), q, qd, tau, rne_options(gravity, std::nullopt));
             },
             "Forward dynamics: joint accelerations for torques tau.", robot..., "q"_a, "qd"_a, "tau"_a, py::kw_only(),
             "gravity"_a = py::none());
  target.def("itorque", [](const RobotHandle& r, const VecX& q, const VecX& qdd) { return itorque(r.model(), q, qdd); },
             "Inertia torque M(q) qdd.", robot..., "q"_a, "qdd"_a);
  target.def("cinertia", [](const RobotHandle& r, const VecX& q) { return cinertia(r.model(), q); },
             "Cartesian (operational-space) inertia matrix, 6x6.", robot..., "q"_a);
  target.def("statics", [](const RobotHandle& r, const VecX& q, const Vec6& w) { return statics(r.model(), q, w); },
             "Joint torques J(q)^T w that balance the tip wrench w = [f; m].", robot..., "q"_a, "wrench"_a);
  target.def("fkine", &fkine_matrix, "Forward kinematics: the tool pose as a 4x4 matrix.", robot..., "q"_a);
  target.def("jacob0", [](const RobotHandle& r, const VecX& q) { return jacob0(r.model(), q); },
             "Jacobian in the world frame, 6xn.", robot..., "q"_a);
  target.def("jacobe", [](const RobotHandle& r, const VecX& q) { return jacobe(r.model(), q); },
             "Jacobian in the end-effector frame, 6xn.", robot..., "q"_a);
}

void bind_robot(py::module_& m) {
  py::class_<RobotHandle> robot(m, "Robot", "A robot loaded by load_robot(); its methods are the toolbox's.");
  robot.def_property_readonly("n", [](const RobotHandle& r) { return r.model().n(); }, "number of joints")
      .def_property_readonly("name", [](const RobotHandle& r) { return r.robot().name; })
      .def_property_readonly("gravity", [](const RobotHandle& r) { return r.robot().gravity; },
                             "the base's upward acceleration, [0 0 9.81] (the MATLAB toolbox's convention)")
      .def_property_readonly("configurations", &RobotHandle::configuration_names, "names of the named configurations")
      .def_property_readonly("warnings", &RobotHandle::warnings, "physically unrealisable data found when loading")
      .def_property_readonly("link_masses", &link_masses, "each link's mass (kg): the toolbox's [p560.links.m]")
      .def("configuration", &RobotHandle::configuration, "A named configuration (qz, qr, qs, qn).", "name"_a)
      .def("payload", &RobotHandle::payload, "The toolbox's payload(m, p): replaces the last link's mass and COM.",
           "mass"_a, "com"_a)
      .def("__repr__", [](const RobotHandle& r) {
        return "<dynlab.Robot " + r.robot().name + ", " + std::to_string(r.model().n()) + " joints>";
      });
  bind_toolbox_functions(robot);
  bind_toolbox_functions(m, py::arg("robot"));
}

void bind_trajectory(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory", "jtraj's result: t and q, qd, qdd with one row per sample.")
      .def_readonly("t", &Trajectory::t)
      .def_readonly("q", &Trajectory::q)
      .def_readonly("qd", &Trajectory::qd)
      .def_readonly("qdd", &Trajectory::qdd);
  m.def("jtraj", [](const VecX& q0, const VecX& q1, int steps) { return jtraj(q0, q1, steps); },
        "Quintic joint trajectory from q0 to q1 in `steps` samples (toolbox jtraj).", "q0"_a, "q1"_a, "steps"_a);
}

}  // namespace

}  // namespace dynlab::python

PYBIND11_MODULE(dynlab, m) {
  using namespace dynlab;
  using namespace dynlab::python;
  m.doc() = module_doc;
  m.attr("__version__") = project_version;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("load_robot",
        [](const std::string& name, const std::optional<std::string>& base, const std::optional<std::string>& tip, bool strict) {
          return RobotHandle(name, base.value_or(""), tip.value_or(""), strict);
        },
        "A shipped model (puma560, puma560akb, twolink, stanford, ...), a dynlab robot XML or a URDF.",
        "name"_a, py::kw_only(), "base"_a = py::none(), "tip"_a = py::none(), "strict"_a = false);
  m.def("shipped_models", &shipped_models, "The names of the shipped robot models.");
  m.def("display", &display, "The toolbox's display of `name = value`, through dynlab's number policy.",
        "name"_a, "value"_a);
  bind_robot(m);
  bind_trajectory(m);
}
