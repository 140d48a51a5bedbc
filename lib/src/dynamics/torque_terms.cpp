// τ(t) split into M q̈, C q̇, G and F along a trajectory (torque_terms.hpp).
#include "dynlab/dynamics/torque_terms.hpp"

#include <cmath>
#include <stdexcept>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/friction.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"

namespace dynlab {

std::string torque_term_symbol(TorqueTerm term) {
  switch (term) {
    case TorqueTerm::inertial:
      return "M(q)q̈";
    case TorqueTerm::coriolis:
      return "C(q,q̇)q̇";
    case TorqueTerm::gravity:
      return "G(q)";
    case TorqueTerm::friction:
      return "F(q̇)";
  }
  return "";
}

std::string torque_term_name(TorqueTerm term) {
  switch (term) {
    case TorqueTerm::inertial:
      return "inertial";
    case TorqueTerm::coriolis:
      return "Coriolis and centripetal";
    case TorqueTerm::gravity:
      return "gravity";
    case TorqueTerm::friction:
      return "friction";
  }
  return "";
}

const MatX& TorqueTerms::term(TorqueTerm which) const {
  switch (which) {
    case TorqueTerm::inertial:
      return inertial;
    case TorqueTerm::coriolis:
      return coriolis;
    case TorqueTerm::gravity:
      return gravity;
    case TorqueTerm::friction:
      break;
  }
  return friction;
}

namespace {

void check(const Model& model, const Trajectory& tr) {
  const Eigen::Index M = tr.q.rows(), n = model.n();
  if (tr.q.cols() != n || tr.qd.cols() != n || tr.qdd.cols() != n)
    throw std::invalid_argument("torque_terms: q, qd and qdd need one column per joint");
  if (tr.qd.rows() != M || tr.qdd.rows() != M || tr.t.size() != M)
    throw std::invalid_argument("torque_terms: t, q, qd and qdd need the same number of samples");
  if (!tr.q.allFinite() || !tr.qd.allFinite() || !tr.qdd.allFinite() || !tr.t.allFinite())
    throw std::invalid_argument("torque_terms: a non-finite value in the trajectory");
}

}  // namespace

TorqueTerms torque_terms(const Model& model, const Trajectory& tr) {
  check(model, tr);
  const Eigen::Index M = tr.q.rows(), n = model.n();
  TorqueTerms out;
  out.t = tr.t;
  for (MatX* m : {&out.inertial, &out.coriolis, &out.gravity, &out.friction}) m->resize(M, n);
  CrbaData crba;
  JointMat C;
  JointVec G;
  for (Eigen::Index k = 0; k < M; ++k) {
    const VecX q = tr.q.row(k).transpose(), qd = tr.qd.row(k).transpose(),
               qdd = tr.qdd.row(k).transpose();
    inertia(model, q, {}, crba);
    coriolis(model, q, qd, C);
    gravload(model, q, G);
    out.inertial.row(k) = (crba.M * qdd).transpose();
    out.coriolis.row(k) = (C * qd).transpose();
    out.gravity.row(k) = G.transpose();
    out.friction.row(k) = -friction(model, qd).transpose();
  }
  out.total = out.inertial + out.coriolis + out.gravity + out.friction;
  return out;
}

PeakTorque peak_torque(const TorqueTerms& terms) {
  if (terms.total.size() == 0) throw std::invalid_argument("peak_torque: an empty trajectory");
  PeakTorque peak;
  Eigen::Index row = 0, col = 0;
  terms.total.cwiseAbs().maxCoeff(&row, &col);
  peak.sample = row;
  peak.joint = static_cast<int>(col);
  peak.t = terms.t.size() > row ? terms.t(row) : 0.0;
  peak.tau = terms.total(row, col);
  const double sign = peak.tau < 0 ? -1.0 : 1.0;
  double best = -INFINITY;
  for (const TorqueTerm which : torque_term_order) {
    const double value = terms.term(which)(row, col);
    if (sign * value > best) {
      best = sign * value;
      peak.term = which;
      peak.term_value = value;
    }
  }
  return peak;
}

}  // namespace dynlab
