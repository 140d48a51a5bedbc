// dynlab-bench: lib's dynamics on the Puma 560 against Orocos KDL and MuJoCo, in one process on the
// identical robot (both peers are built from lib/models/puma560.xml's numbers at start-up).
//
//   build/bin/dynlab-bench --benchmark_repetitions=10     (bench/run does this, pinned to a core)
//   build/bin/dynlab-bench --check                        (the agreement checks only; a ctest)
//
// Before anything is timed, every peer's result is compared with dynlab's at random states (rne
// torques, M(q), G(q), the Jacobian); a disagreement aborts the run with exit code 2. After the
// runs a table gives the medians (CPU time per call) and the ratios dynlab/peer.
//
// What is timed, from joint values to the result in each library's own output:
//   rne       dynlab rne(model, q, qd, qdd, options, data), rigid body (friction and motor
//                    inertia off, as the peers have neither)
//             KDL    ChainIdSolver_RNE::CartToJnt
//             MuJoCo mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 1)
//   inertia   dynlab inertia(model, q, options, crba_data), no motor inertia (the CRBA)
//             KDL    ChainDynParam::JntToMass
//             MuJoCo mj_kinematics + mj_comPos + mj_crb + mj_fullM (dense, as the others)
//   gravload  dynlab gravload(model, q, G) (a JointVec); KDL JntToGravity;
//             MuJoCo mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 0) at qvel = 0
//   jacob0    dynlab jacob0(model, q, J) (a JointJacobian); KDL ChainJntToJacSolver::JntToJac;
//             MuJoCo mj_kinematics + mj_comPos + mj_jac at the last body's origin
//   jacobe    dynlab jacobe(model, q, J); KDL has no jacobe: JntToJac, ChainFkSolverPos_recursive
//             and Jacobian::changeBase into the tool frame, as a KDL user writes it
//   coriolis  dynlab coriolis(model, q, qd, C), the n x n matrix (no peer computes that matrix:
//             its goal is a ratio to KDL's rne)
//   rne_trajectory/M  dynlab rne_trajectory on M x 6 inputs; rne_per_row/M the same rows through
//             one allocation-free rne call each (copying each row into a VecX, as it does)
// MuJoCo reads its inputs from mjData, so its timings include copying q (qd, qdd) there.
#include <benchmark/benchmark.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/version.hpp"

#ifdef DYNLAB_BENCH_HAVE_KDL
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#endif
#ifdef DYNLAB_BENCH_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

namespace {

using namespace dynlab;

// ---------------------------------------------------------------------------------------------
// The robot and the states every implementation is timed on.

const Model& puma() {
  static const Model model(load_robot("puma560").robot);
  return model;
}

constexpr std::size_t pool_size = 64;  // a power of two: the loops cycle with a mask

/// Random states within the joint limits (qd in +-2 rad/s, qdd in +-5 rad/s^2), fixed seed.
struct States {
  std::vector<VecX> q, qd, qdd;
};

const States& states() {
  static const States s = [] {
    States out;
    const Model& m = puma();
    std::mt19937_64 rng(20240560);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (std::size_t k = 0; k < pool_size; ++k) {
      VecX q(m.n()), qd(m.n()), qdd(m.n());
      for (int j = 0; j < m.n(); ++j) {
        const auto& lim = m.robot().links[static_cast<std::size_t>(j)].qlim;
        const double lo = lim ? lim->lower : -M_PI, hi = lim ? lim->upper : M_PI;
        q(j) = lo + (hi - lo) * 0.5 * (unit(rng) + 1.0);
        qd(j) = 2.0 * unit(rng);
        qdd(j) = 5.0 * unit(rng);
      }
      out.q.push_back(q);
      out.qd.push_back(qd);
      out.qdd.push_back(qdd);
    }
    return out;
  }();
  return s;
}

RneOptions rigid_rne() {
  RneOptions o;
  o.friction = false;
  o.motor_inertia = false;
  return o;
}

InertiaOptions rigid_inertia() {
  InertiaOptions o;
  o.motor_inertia = false;
  return o;
}

/// Standard-DH link j's fixed part Tz(d) Tx(a) Rx(alpha), from the robot file's numbers (not from
/// lib's compiled Model, so that the peers are built independently of it).
Transform dh_post(const Link& link) {
  const double ca = std::cos(link.dh.alpha), sa = std::sin(link.dh.alpha);
  Transform T;
  T.R << 1, 0, 0, 0, ca, -sa, 0, sa, ca;
  T.p = Vec3(link.dh.a, 0, link.dh.d);
  return T;
}

/// The peers are built for what the Puma is: a standard-DH chain of revolute joints, no base or
/// tool transform.
void require_standard_dh_revolute(const Robot& robot) {
  for (const Link& link : robot.links)
    if (link.convention != Convention::standard_dh || link.type != JointType::revolute)
      throw std::runtime_error("the peers are built for standard-DH revolute chains only");
  if (!robot.base.R.isIdentity(0) || !robot.base.p.isZero(0) || !robot.tool.R.isIdentity(0) ||
      !robot.tool.p.isZero(0))
    throw std::runtime_error("the peers are built for an identity base and tool");
}

/// max |a - b| / max |b|: the error relative to the size of the quantity (infinite on a NaN or a
/// size mismatch).
double relative_error(const Eigen::Ref<const MatX>& a, const Eigen::Ref<const MatX>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  double scale = 1e-300, err = 0;
  for (Eigen::Index j = 0; j < b.cols(); ++j)
    for (Eigen::Index i = 0; i < b.rows(); ++i) {
      scale = std::max(scale, std::abs(b(i, j)));
      const double e = std::abs(a(i, j) - b(i, j));
      err = std::isnan(e) || e > err ? e : err;
    }
  return std::isfinite(err) ? err / scale : INFINITY;
}

// ---------------------------------------------------------------------------------------------
// Orocos KDL

#ifdef DYNLAB_BENCH_HAVE_KDL
struct KdlPuma {
  KDL::Chain chain;  // the solvers keep a reference to it: KdlPuma never moves
  std::unique_ptr<KDL::ChainIdSolver_RNE> id;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::vector<KDL::JntArray> q, qd, qdd;  // the states, converted once
  KDL::Wrenches fext;
  KDL::JntArray tau, g;
  KDL::JntSpaceInertiaMatrix M;
  KDL::Jacobian J;
  KDL::Frame tip;

  explicit KdlPuma(const Robot& robot) {
    require_standard_dh_revolute(robot);
    for (const Link& link : robot.links) {
      const LinkDynamics& d = link.dyn;
      // KDL's segment: the joint at its root, then f_tip (standard DH: Rz(q) * DH(a, alpha, d, 0)),
      // its inertia in the tip frame (= DH frame j), COM r, rotational inertia about the COM.
      chain.addSegment(KDL::Segment(
          link.name, KDL::Joint(link.name, KDL::Joint::RotZ, 1.0, link.offset),
          KDL::Frame::DH(link.dh.a, link.dh.alpha, link.dh.d, 0.0),
          KDL::RigidBodyInertia(d.m, KDL::Vector(d.r.x(), d.r.y(), d.r.z()),
                                KDL::RotationalInertia(d.I(0, 0), d.I(1, 1), d.I(2, 2), d.I(0, 1),
                                                       d.I(0, 2), d.I(1, 2)))));
    }
    // The robot's gravity is the upward acceleration of the base; KDL takes gravity itself.
    const KDL::Vector grav(-robot.gravity.x(), -robot.gravity.y(), -robot.gravity.z());
    id = std::make_unique<KDL::ChainIdSolver_RNE>(chain, grav);
    dyn = std::make_unique<KDL::ChainDynParam>(chain, grav);
    jac = std::make_unique<KDL::ChainJntToJacSolver>(chain);
    fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain);
    const unsigned n = chain.getNrOfJoints();
    fext.assign(chain.getNrOfSegments(), KDL::Wrench::Zero());
    tau = KDL::JntArray(n);
    g = KDL::JntArray(n);
    M = KDL::JntSpaceInertiaMatrix(n);
    J = KDL::Jacobian(n);
    for (std::size_t k = 0; k < pool_size; ++k) {
      q.push_back(to_kdl(states().q[k]));
      qd.push_back(to_kdl(states().qd[k]));
      qdd.push_back(to_kdl(states().qdd[k]));
    }
  }
  KdlPuma(const KdlPuma&) = delete;
  KdlPuma& operator=(const KdlPuma&) = delete;

  static KDL::JntArray to_kdl(const VecX& v) {
    KDL::JntArray a(static_cast<unsigned>(v.size()));
    a.data = v;
    return a;
  }
  static void ok(int status, const char* what) {
    if (status < 0) throw std::runtime_error(std::string("KDL ") + what + " failed");
  }
  VecX rne(std::size_t k) {
    ok(id->CartToJnt(q[k], qd[k], qdd[k], fext, tau), "CartToJnt");
    return tau.data;
  }
  MatX inertia(std::size_t k) {
    ok(dyn->JntToMass(q[k], M), "JntToMass");
    return M.data;
  }
  VecX gravload(std::size_t k) {
    ok(dyn->JntToGravity(q[k], g), "JntToGravity");
    return g.data;
  }
  MatX jacob0(std::size_t k) {
    ok(jac->JntToJac(q[k], J), "JntToJac");
    return J.data;
  }
  /// The Jacobian in the tool frame: KDL's JntToJac (base frame), rotated by the tip's pose.
  void jacobe_into(std::size_t k) {
    fk->JntToCart(q[k], tip);
    jac->JntToJac(q[k], J);
    J.changeBase(tip.M.Inverse());
  }
  MatX jacobe(std::size_t k) {
    jacobe_into(k);
    return J.data;
  }
};

KdlPuma& kdl() {
  static KdlPuma instance(puma().robot());
  return instance;
}
#endif

// ---------------------------------------------------------------------------------------------
// MuJoCo

#ifdef DYNLAB_BENCH_HAVE_MUJOCO
std::string mjcf_path() {
  if (const char* env = std::getenv("DYNLAB_BENCH_MJCF")) return env;
  return DYNLAB_BENCH_MJCF;
}

struct MujocoPuma {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int nv = 0;
  int last_body = 0;
  std::vector<std::string> corrected;  ///< bodies whose compiled inertials were replaced

  explicit MujocoPuma(const Robot& robot) {
    require_standard_dh_revolute(robot);
    char error[1024] = "";
    const std::string path = mjcf_path();
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!m) throw std::runtime_error("MuJoCo could not load " + path + ": " + error);
    d = mj_makeData(m);
    nv = m->nv;
    const int n = robot.n();
    if (m->nbody != n + 1 || m->nv != n || m->njnt != n)
      throw std::runtime_error(path + ": expected a chain of " + std::to_string(n) + " hinges");
    last_body = n;
    for (int j = 0; j < n; ++j) {
      const int b = j + 1;  // body 0 is the world
      const Link& link = robot.links[static_cast<std::size_t>(j)];
      // Kinematics: body b's pose in its parent is link j-1's fixed DH part (identity for b = 1).
      const Transform X =
          j == 0 ? Transform::identity() : dh_post(robot.links[static_cast<std::size_t>(j - 1)]);
      if (m->body_parentid[b] != b - 1 || m->body_jntnum[b] != 1 ||
          m->jnt_type[m->body_jntadr[b]] != mjJNT_HINGE)
        throw std::runtime_error(path + ": body " + std::to_string(b) + " is not hinge " +
                                 std::to_string(b) + " of a serial chain");
      const mjtNum* axis = m->jnt_axis + 3 * m->body_jntadr[b];
      const mjtNum* jpos = m->jnt_pos + 3 * m->body_jntadr[b];
      if (std::abs(axis[0]) + std::abs(axis[1]) + std::abs(axis[2] - 1) > 1e-12 ||
          std::abs(jpos[0]) + std::abs(jpos[1]) + std::abs(jpos[2]) > 1e-12)
        throw std::runtime_error(path + ": joint " + std::to_string(b) + " is not z at the origin");
      const Mat3 R = rotation(m->body_quat + 4 * b);
      const Vec3 p(m->body_pos[3 * b], m->body_pos[3 * b + 1], m->body_pos[3 * b + 2]);
      if ((R - X.R).cwiseAbs().maxCoeff() > 1e-12 || (p - X.p).cwiseAbs().maxCoeff() > 1e-12)
        throw std::runtime_error(path + ": body " + std::string(mj_id2name(m, mjOBJ_BODY, b)) +
                                 " is not where the DH table puts it");
      // Link j's inertial in body b's frame (= DH frame j-1 rotated by q_j): the link's own frame
      // is Tz(d) Tx(a) Rx(alpha) from it, so COM = post * r and I = R_post I R_post^T about it.
      const Transform post = dh_post(link);
      const Vec3 com = post * link.dyn.r;
      const Mat3 I = post.R * link.dyn.I * post.R.transpose();
      Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
      Mat3 V = eig.eigenvectors();
      if (V.determinant() < 0) V.col(2) = -V.col(2);  // a rotation, not a reflection
      const Eigen::Quaterniond quat(V);
      const Mat3 I_compiled = inertia_in_body(b);
      const bool differs = std::abs(m->body_mass[b] - link.dyn.m) > 1e-12 ||
                           (I_compiled - I).cwiseAbs().maxCoeff() > 1e-12 ||
                           std::abs(m->body_ipos[3 * b] - com.x()) +
                                   std::abs(m->body_ipos[3 * b + 1] - com.y()) +
                                   std::abs(m->body_ipos[3 * b + 2] - com.z()) >
                               1e-12;
      if (differs) corrected.push_back(mj_id2name(m, mjOBJ_BODY, b));
      m->body_mass[b] = link.dyn.m;
      for (int c = 0; c < 3; ++c) {
        m->body_ipos[3 * b + c] = com(c);
        m->body_inertia[3 * b + c] = eig.eigenvalues()(c);
      }
      m->body_iquat[4 * b] = quat.w();
      m->body_iquat[4 * b + 1] = quat.x();
      m->body_iquat[4 * b + 2] = quat.y();
      m->body_iquat[4 * b + 3] = quat.z();
      if ((inertia_in_body(b) - I).cwiseAbs().maxCoeff() > 1e-14)
        throw std::runtime_error("MuJoCo body inertia did not take the value written");
      // Nothing but rigid bodies: no armature (it would enter mj_crb), no damping.
      m->dof_armature[b - 1] = 0;
      m->dof_damping[b - 1] = 0;
    }
    // The subtree masses are compile-time constants that mj_comPos reads.
    for (int b = 0; b < m->nbody; ++b) m->body_subtreemass[b] = m->body_mass[b];
    for (int b = m->nbody - 1; b > 0; --b)
      m->body_subtreemass[m->body_parentid[b]] += m->body_subtreemass[b];
    for (int c = 0; c < 3; ++c) m->opt.gravity[c] = -robot.gravity(c);
    m->opt.disableflags &= ~mjDSBL_GRAVITY;
    mj_setConst(m, d);
    mj_resetData(m, d);
  }
  ~MujocoPuma() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  MujocoPuma(const MujocoPuma&) = delete;
  MujocoPuma& operator=(const MujocoPuma&) = delete;

  static Mat3 rotation(const mjtNum* quat) {
    mjtNum R[9];
    mju_quat2Mat(R, quat);
    Mat3 out;
    out << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    return out;
  }
  /// Body b's inertia about its COM, in body axes, as the mjModel holds it.
  Mat3 inertia_in_body(int b) const {
    const Mat3 R = rotation(m->body_iquat + 4 * b);
    const Vec3 diag(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
    return R * diag.asDiagonal() * R.transpose();
  }

  // The timed bodies. Inputs are copied from the pool into mjData (MuJoCo reads them there).
  void set_q(const VecX& q) { mju_copy(d->qpos, q.data(), nv); }
  void rne_into(const VecX& q, const VecX& qd, const VecX& qdd, mjtNum* tau) {
    set_q(q);
    mju_copy(d->qvel, qd.data(), nv);
    mju_copy(d->qacc, qdd.data(), nv);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 1, tau);
  }
  void inertia_into(const VecX& q, mjtNum* M) {
    set_q(q);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_fullM(m, M, d->qM);
  }
  void gravload_into(const VecX& q, mjtNum* g) {
    set_q(q);
    mju_zero(d->qvel, nv);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 0, g);
  }
  void jacob0_into(const VecX& q, mjtNum* jacp, mjtNum* jacr) {
    set_q(q);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jac(m, d, jacp, jacr, d->xpos + 3 * last_body, last_body);
  }

  // The same, as Eigen results, for the checks.
  VecX rne(std::size_t k) {
    VecX tau(nv);
    rne_into(states().q[k], states().qd[k], states().qdd[k], tau.data());
    return tau;
  }
  MatX inertia(std::size_t k) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(nv, nv);
    inertia_into(states().q[k], M.data());
    return M;
  }
  VecX gravload(std::size_t k) {
    VecX g(nv);
    gravload_into(states().q[k], g.data());
    return g;
  }
  MatX jacob0(std::size_t k) {
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, nv), jr(3, nv);
    jacob0_into(states().q[k], jp.data(), jr.data());
    MatX J(6, nv);
    J << jp, jr;
    return J;
  }
};

MujocoPuma& mujoco() {
  static MujocoPuma instance(puma().robot());
  return instance;
}
#endif

// ---------------------------------------------------------------------------------------------
// The numerical agreement check, before any timing.

VecX dynlab_rne(std::size_t k) {
  NewtonEulerData data;
  rne(puma(), states().q[k], states().qd[k], states().qdd[k], rigid_rne(), data);
  return data.tau;
}
MatX dynlab_inertia(std::size_t k) {
  CrbaData data;
  inertia(puma(), states().q[k], rigid_inertia(), data);
  return data.M;
}
std::string show(const MatX& x) {
  std::ostringstream out;
  out << x.format(Eigen::IOFormat(8, 0, " ", "\n", "    "));
  return out.str();
}

/// Compares every peer with dynlab at a few states; prints the worst errors. False on disagreement.
bool check_agreement() {
  struct Check {
    std::string what;
    std::function<MatX(std::size_t)> peer, reference;
    double tolerance;
  };
  std::vector<Check> checks;
  // dynlab's results in the allocation-free forms that are timed.
  auto dyn_grav = [](std::size_t k) {
    JointVec G;
    gravload(puma(), states().q[k], G);
    return MatX(G);
  };
  auto dyn_jac = [](std::size_t k) {
    JointJacobian J;
    jacob0(puma(), states().q[k], J);
    return MatX(J);
  };
  auto dyn_jace = [](std::size_t k) {
    JointJacobian J;
    jacobe(puma(), states().q[k], J);
    return MatX(J);
  };
  checks.push_back({"coriolis  by rne vs dynlab",
                    [](std::size_t k) {
                      return coriolis_by_rne(puma(), states().q[k], states().qd[k]);
                    },
                    [](std::size_t k) {
                      JointMat C;
                      coriolis(puma(), states().q[k], states().qd[k], C);
                      return MatX(C);
                    },
                    1e-12});
#ifdef DYNLAB_BENCH_HAVE_KDL
  checks.push_back({"rne       KDL vs dynlab", [](std::size_t k) { return MatX(kdl().rne(k)); },
                    dynlab_rne, 1e-9});
  checks.push_back({"inertia   KDL vs dynlab", [](std::size_t k) { return kdl().inertia(k); },
                    dynlab_inertia, 1e-9});
  checks.push_back({"gravload  KDL vs dynlab",
                    [](std::size_t k) { return MatX(kdl().gravload(k)); }, dyn_grav, 1e-9});
  checks.push_back(
      {"jacob0    KDL vs dynlab", [](std::size_t k) { return kdl().jacob0(k); }, dyn_jac, 1e-9});
  checks.push_back(
      {"jacobe    KDL vs dynlab", [](std::size_t k) { return kdl().jacobe(k); }, dyn_jace, 1e-9});
#endif
#ifdef DYNLAB_BENCH_HAVE_MUJOCO
  checks.push_back({"rne       MuJoCo vs dynlab",
                    [](std::size_t k) { return MatX(mujoco().rne(k)); }, dynlab_rne, 1e-9});
  checks.push_back({"inertia   MuJoCo vs dynlab", [](std::size_t k) { return mujoco().inertia(k); },
                    dynlab_inertia, 1e-9});
  checks.push_back({"gravload  MuJoCo vs dynlab",
                    [](std::size_t k) { return MatX(mujoco().gravload(k)); }, dyn_grav, 1e-9});
  checks.push_back({"jacob0    MuJoCo vs dynlab", [](std::size_t k) { return mujoco().jacob0(k); },
                    dyn_jac, 1e-9});
#endif
  constexpr std::size_t n_states = 8;
  bool ok = true;
  std::printf("Agreement at %zu random states, max |x - x_ref| / max |x_ref|:\n", n_states);
  for (const Check& c : checks) {
    double worst = 0;
    std::size_t worst_k = 0;
    for (std::size_t k = 0; k < n_states; ++k) {
      const double e = relative_error(c.peer(k), c.reference(k));
      if (!(e <= worst)) {
        worst = e;
        worst_k = k;
      }
    }
    const bool pass = worst <= c.tolerance;
    std::printf("  %-28s %9.2e  (limit %.0e)  %s\n", c.what.c_str(), worst, c.tolerance,
                pass ? "ok" : "DISAGREES");
    if (!pass) {
      ok = false;
      std::fprintf(stderr, "dynlab-bench: %s DISAGREE at state %zu, q = [%s]\n", c.what.c_str(),
                   worst_k, show(states().q[worst_k].transpose()).c_str());
      std::fprintf(stderr, "  got:\n%s\n  dynlab:\n%s\n", show(c.peer(worst_k)).c_str(),
                   show(c.reference(worst_k)).c_str());
    }
  }
#ifdef DYNLAB_BENCH_HAVE_MUJOCO
  if (!mujoco().corrected.empty()) {
    std::printf("  MuJoCo: inertials written from the robot file into");
    for (const std::string& b : mujoco().corrected) std::printf(" %s", b.c_str());
    std::printf(" (the MJCF's placeholders)\n");
  }
#endif
  return ok;
}

// ---------------------------------------------------------------------------------------------
// The benchmarks. Each cycles through the same pool of states.

constexpr int trajectory_rows[] = {10, 100, 1000};

/// M rows of the pool's states, as rne_trajectory takes them.
struct TrajectoryInputs {
  MatX Q, Qd, Qdd;
};
TrajectoryInputs trajectory_inputs(const Model& m, int rows) {
  const States& S = states();
  TrajectoryInputs in{MatX(rows, m.n()), MatX(rows, m.n()), MatX(rows, m.n())};
  for (int r = 0; r < rows; ++r) {
    const std::size_t k = static_cast<std::size_t>(r) & (pool_size - 1);
    in.Q.row(r) = S.q[k].transpose();
    in.Qd.row(r) = S.qd[k].transpose();
    in.Qdd.row(r) = S.qdd[k].transpose();
  }
  return in;
}

template <typename F>
void cycle(benchmark::State& state, F&& f) {
  std::size_t k = 0;
  for (auto _ : state) {
    f(k);
    benchmark::ClobberMemory();
    k = (k + 1) & (pool_size - 1);
  }
}

void register_benchmarks() {
  const auto ns = benchmark::kNanosecond;
  const States& S = states();
  const Model& m = puma();

  benchmark::RegisterBenchmark("rne/dynlab", [&S, &m](benchmark::State& st) {
    NewtonEulerData data;
    const RneOptions o = rigid_rne();
    cycle(st, [&](std::size_t k) {
      rne(m, S.q[k], S.qd[k], S.qdd[k], o, data);
      benchmark::DoNotOptimize(data.tau.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("inertia/dynlab", [&S, &m](benchmark::State& st) {
    CrbaData data;
    const InertiaOptions o = rigid_inertia();
    cycle(st, [&](std::size_t k) {
      inertia(m, S.q[k], o, data);
      benchmark::DoNotOptimize(data.M.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("gravload/dynlab", [&S, &m](benchmark::State& st) {
    JointVec G;
    cycle(st, [&](std::size_t k) {
      gravload(m, S.q[k], G);
      benchmark::DoNotOptimize(G.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("jacob0/dynlab", [&S, &m](benchmark::State& st) {
    JointJacobian J;
    cycle(st, [&](std::size_t k) {
      jacob0(m, S.q[k], J);
      benchmark::DoNotOptimize(J.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("jacobe/dynlab", [&S, &m](benchmark::State& st) {
    JointJacobian J;
    cycle(st, [&](std::size_t k) {
      jacobe(m, S.q[k], J);
      benchmark::DoNotOptimize(J.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("coriolis/dynlab", [&S, &m](benchmark::State& st) {
    JointMat C;
    cycle(st, [&](std::size_t k) {
      coriolis(m, S.q[k], S.qd[k], C);
      benchmark::DoNotOptimize(C.data());
    });
  })->Unit(ns);
  for (const int rows : trajectory_rows) {
    benchmark::RegisterBenchmark("rne_trajectory/dynlab", [&m, rows](benchmark::State& st) {
      const TrajectoryInputs in = trajectory_inputs(m, rows);
      const RneOptions o = rigid_rne();
      for (auto _ : st) {
        MatX tau = rne_trajectory(m, in.Q, in.Qd, in.Qdd, o);
        benchmark::DoNotOptimize(tau.data());
        benchmark::ClobberMemory();
      }
      st.SetItemsProcessed(st.iterations() * rows);
    })->Arg(rows)->Unit(rows >= 1000 ? benchmark::kMicrosecond : ns);
    benchmark::RegisterBenchmark("rne_per_row/dynlab", [&m, rows](benchmark::State& st) {
      const TrajectoryInputs in = trajectory_inputs(m, rows);
      const RneOptions o = rigid_rne();
      NewtonEulerData data;
      VecX q(m.n()), qd(m.n()), qdd(m.n());
      MatX tau(rows, m.n());
      for (auto _ : st) {
        for (int r = 0; r < rows; ++r) {
          q = in.Q.row(r).transpose();
          qd = in.Qd.row(r).transpose();
          qdd = in.Qdd.row(r).transpose();
          rne(m, q, qd, qdd, o, data);
          tau.row(r) = data.tau.transpose();
        }
        benchmark::DoNotOptimize(tau.data());
        benchmark::ClobberMemory();
      }
      st.SetItemsProcessed(st.iterations() * rows);
    })->Arg(rows)->Unit(rows >= 1000 ? benchmark::kMicrosecond : ns);
  }

#ifdef DYNLAB_BENCH_HAVE_KDL
  benchmark::RegisterBenchmark("rne/kdl", [](benchmark::State& st) {
    KdlPuma& K = kdl();
    cycle(st, [&](std::size_t k) {
      K.id->CartToJnt(K.q[k], K.qd[k], K.qdd[k], K.fext, K.tau);
      benchmark::DoNotOptimize(K.tau.data.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("inertia/kdl", [](benchmark::State& st) {
    KdlPuma& K = kdl();
    cycle(st, [&](std::size_t k) {
      K.dyn->JntToMass(K.q[k], K.M);
      benchmark::DoNotOptimize(K.M.data.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("gravload/kdl", [](benchmark::State& st) {
    KdlPuma& K = kdl();
    cycle(st, [&](std::size_t k) {
      K.dyn->JntToGravity(K.q[k], K.g);
      benchmark::DoNotOptimize(K.g.data.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("jacob0/kdl", [](benchmark::State& st) {
    KdlPuma& K = kdl();
    cycle(st, [&](std::size_t k) {
      K.jac->JntToJac(K.q[k], K.J);
      benchmark::DoNotOptimize(K.J.data.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("jacobe/kdl", [](benchmark::State& st) {
    KdlPuma& K = kdl();
    cycle(st, [&](std::size_t k) {
      K.jacobe_into(k);
      benchmark::DoNotOptimize(K.J.data.data());
    });
  })->Unit(ns);
#endif

#ifdef DYNLAB_BENCH_HAVE_MUJOCO
  benchmark::RegisterBenchmark("rne/mujoco", [&S](benchmark::State& st) {
    MujocoPuma& J = mujoco();
    std::vector<mjtNum> tau(static_cast<std::size_t>(J.nv));
    cycle(st, [&](std::size_t k) {
      J.rne_into(S.q[k], S.qd[k], S.qdd[k], tau.data());
      benchmark::DoNotOptimize(tau.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("inertia/mujoco", [&S](benchmark::State& st) {
    MujocoPuma& J = mujoco();
    std::vector<mjtNum> M(static_cast<std::size_t>(J.nv * J.nv));
    cycle(st, [&](std::size_t k) {
      J.inertia_into(S.q[k], M.data());
      benchmark::DoNotOptimize(M.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("gravload/mujoco", [&S](benchmark::State& st) {
    MujocoPuma& J = mujoco();
    std::vector<mjtNum> g(static_cast<std::size_t>(J.nv));
    cycle(st, [&](std::size_t k) {
      J.gravload_into(S.q[k], g.data());
      benchmark::DoNotOptimize(g.data());
    });
  })->Unit(ns);
  benchmark::RegisterBenchmark("jacob0/mujoco", [&S](benchmark::State& st) {
    MujocoPuma& J = mujoco();
    std::vector<mjtNum> jp(static_cast<std::size_t>(3 * J.nv)), jr(jp.size());
    cycle(st, [&](std::size_t k) {
      J.jacob0_into(S.q[k], jp.data(), jr.data());
      benchmark::DoNotOptimize(jp.data());
      benchmark::DoNotOptimize(jr.data());
    });
  })->Unit(ns);
#endif
}

// ---------------------------------------------------------------------------------------------
// The summary: same-process medians and ratios.

/// The console reporter, which also keeps every repetition's CPU time per call (in ns) and the
/// library's median aggregates. With repetitions it shows only the aggregates.
class Collector : public benchmark::ConsoleReporter {
 public:
  struct Stats {
    std::vector<double> samples;  // ns per call, one per repetition
    double median_aggregate = NAN;
  };
  std::map<std::string, Stats> stats;

  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> shown;
    for (const Run& r : runs) {
      if (r.error_occurred) {
        shown.push_back(r);
        continue;
      }
      const std::string key =
          r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args);
      const double to_ns = r.time_unit == benchmark::kMicrosecond   ? 1e3
                           : r.time_unit == benchmark::kMillisecond ? 1e6
                           : r.time_unit == benchmark::kSecond      ? 1e9
                                                                    : 1.0;
      if (r.run_type == Run::RT_Aggregate) {
        if (r.aggregate_name == "median")
          stats[key].median_aggregate = r.GetAdjustedCPUTime() * to_ns;
        shown.push_back(r);
      } else {
        stats[key].samples.push_back(r.GetAdjustedCPUTime() * to_ns);
        if (r.repetitions <= 1) shown.push_back(r);
      }
    }
    if (!shown.empty()) ConsoleReporter::ReportRuns(shown);
  }

  /// Median over repetitions (ns per call), NaN if the benchmark did not run.
  double median(const std::string& key) const {
    const auto it = stats.find(key);
    if (it == stats.end()) return NAN;
    std::vector<double> s = it->second.samples;
    if (s.empty()) return it->second.median_aggregate;
    std::sort(s.begin(), s.end());
    const std::size_t h = s.size() / 2;
    return s.size() % 2 ? s[h] : 0.5 * (s[h - 1] + s[h]);
  }
  /// (max - min) / median over the repetitions: how noisy the run was.
  double spread(const std::string& key) const {
    const auto it = stats.find(key);
    if (it == stats.end() || it->second.samples.size() < 2) return NAN;
    const auto [lo, hi] = std::minmax_element(it->second.samples.begin(), it->second.samples.end());
    return (*hi - *lo) / median(key);
  }
  std::size_t repetitions(const std::string& key) const {
    const auto it = stats.find(key);
    return it == stats.end() ? 0 : it->second.samples.size();
  }
};

std::string cell(double ns) {
  if (!std::isfinite(ns)) return "-";
  char buf[32];
  if (ns >= 1e5)
    std::snprintf(buf, sizeof buf, "%.1f us", ns * 1e-3);
  else
    std::snprintf(buf, sizeof buf, "%.0f ns", ns);
  return buf;
}

std::string ratio(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b) || b <= 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", a / b);
  return buf;
}

std::string percent(double x) {
  if (!std::isfinite(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * x);
  return buf;
}

/// The goals: dynlab's time over a KDL time, at most `limit`.
struct Goal {
  const char* row;       ///< the table's row (dynlab's benchmark is row/dynlab)
  const char* kdl_row;   ///< the KDL benchmark it is divided by (kdl_row/kdl)
  double limit;
};
constexpr Goal goals[] = {{"rne", "rne", 0.22},       {"inertia", "inertia", 0.20},
                          {"gravload", "gravload", 0.20}, {"jacob0", "jacob0", 0.20},
                          {"jacobe", "jacobe", 0.20}, {"coriolis", "rne", 1.0}};

std::string verdict(bool met) { return met ? "met" : "MISSED"; }

void print_summary(const Collector& c) {
  std::printf("\nMedians of CPU time per call over %zu repetition(s), same process\n",
              c.repetitions("rne/dynlab"));
  std::printf("%-9s %9s %9s %9s  %10s %13s   %s\n", "", "dynlab", "KDL", "MuJoCo", "dynlab/KDL",
              "dynlab/MuJoCo", "goal (the issue)");
  for (const Goal& g : goals) {
    const std::string a = g.row;
    const double d = c.median(a + "/dynlab");
    const double k = c.median(std::string(g.kdl_row) + "/kdl"), j = c.median(a + "/mujoco");
    if (!std::isfinite(d) && !std::isfinite(k) && !std::isfinite(j)) continue;
    std::string goal = "-";
    if (std::isfinite(d) && std::isfinite(k)) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "dynlab <= %.2f x KDL %s: %s", g.limit, g.kdl_row,
                    verdict(d / k <= g.limit).c_str());
      goal = buf;
    }
    // coriolis has no peer of its own: its ratio is to KDL's rne.
    const double k_shown = a == g.kdl_row ? k : NAN;
    std::printf("%-9s %9s %9s %9s  %10s %13s   %s\n", g.row, cell(d).c_str(), cell(k_shown).c_str(),
                cell(j).c_str(), ratio(d, k).c_str(), ratio(d, j).c_str(), goal.c_str());
  }
  // rne_trajectory: linear in the rows (ns per row flat from 10 to 1000 rows, within 10%); calling
  // rne per row is shown beside it for comparison.
  const double one = c.median("rne/dynlab");
  double first_per_row = NAN, last_per_row = NAN;
  bool any = false;
  for (const int rows : trajectory_rows) {
    const std::string suffix = "/dynlab/" + std::to_string(rows);
    const double t = c.median("rne_trajectory" + suffix), p = c.median("rne_per_row" + suffix);
    if (!std::isfinite(t)) continue;
    if (!any)
      std::printf("\nrne_trajectory (rigid body), M rows; one rne/dynlab call: %s\n",
                  cell(one).c_str());
    any = true;
    if (!std::isfinite(first_per_row)) first_per_row = t / rows;
    last_per_row = t / rows;
    std::printf("  M = %-5d %10s  = %4.0f ns per row;  rne per row: %10s  trajectory/per-row %s\n",
                rows, cell(t).c_str(), t / rows, cell(p).c_str(), ratio(t, p).c_str());
  }
  if (any)
    std::printf("  goal: linear in M, ns per row at the most rows <= 1.10 x at the fewest (%s): %s\n",
                ratio(last_per_row, first_per_row).c_str(),
                verdict(last_per_row <= 1.1 * first_per_row).c_str());
  // How noisy: (max - min) / median over the repetitions, per benchmark.
  std::string noise;
  double worst = 0;
  for (const auto& [key, stats] : c.stats) {
    const double s = c.spread(key);
    if (!std::isfinite(s)) continue;
    worst = std::max(worst, s);
    noise += (noise.empty() ? "" : ", ") + key + " " + percent(s);
  }
  if (!noise.empty())
    std::printf("\nSpread (max - min) / median over the repetitions, worst %s: %s\n",
                percent(worst).c_str(), noise.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (dynlab::answered_version(argc, argv)) return 0;
  // --check: only the agreement checks (ctest runs this), no timing.
  bool check_only = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--check")
      check_only = true;
    else
      argv[kept++] = argv[i];
  }
  argc = kept;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    std::printf("dynlab-bench: %s, %d joints", puma().robot().name.c_str(), puma().n());
#ifdef DYNLAB_BENCH_HAVE_KDL
    std::printf("; Orocos KDL");
#else
    std::printf("; Orocos KDL not built in");
#endif
#ifdef DYNLAB_BENCH_HAVE_MUJOCO
    std::printf("; MuJoCo %s", mj_versionString());
#else
    std::printf("; MuJoCo not built in");
#endif
    std::printf("\n");
    if (!check_agreement()) {
      std::fprintf(stderr, "dynlab-bench: the implementations disagree; nothing was timed\n");
      return 2;
    }
    if (check_only) return 0;
    register_benchmarks();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dynlab-bench: %s\n", e.what());
    return 2;
  }
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  print_summary(collector);
  benchmark::Shutdown();
  return 0;
}
