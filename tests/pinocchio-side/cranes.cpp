// Pinocchio models of three cranes of models/, behind a C interface that
// tests/benches/pinocchio.rs loads. Every function takes and writes vectors in Pinocchio's
// coordinates; the benchmark maps them to and from the model files' coordinates.
//
// Joints are Pinocchio's axis-aligned ones (RX, RY, RZ, PX, PY, PZ), its fastest, with the
// model file's sign conventions moved into the change of coordinates on the Rust side
// instead of into unaligned joint axes.

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/multibody/joint.hpp>

#include <cstring>
#include <new>

namespace {

using pinocchio::Inertia;
using pinocchio::JointIndex;
using pinocchio::SE3;
using Eigen::Matrix3d;
using Eigen::Vector3d;

struct Crane {
  pinocchio::Model model;
  pinocchio::Data data;
  Eigen::VectorXd q, v, w;

  explicit Crane(pinocchio::Model m)
      : model(std::move(m)), data(model), q(model.nq), v(model.nv), w(model.nv) {}
};

SE3 at(double x, double y, double z) { return SE3(Matrix3d::Identity(), Vector3d(x, y, z)); }

Inertia point_mass(double mass, const Vector3d &where) {
  return Inertia(mass, where, Matrix3d::Zero());
}

// Parameters arrive in the order of the model file's [parameters] table; the names are
// exported so that the caller can refuse a model file whose table has changed.
const char *const OVERHEAD_PARAMETERS = "R,m_t,m_b,m_p,I_p,g";
const char *const DOUBLE_PENDULUM_PARAMETERS = "M,m_h,m_p,I_h,I_p,l2,g";
const char *const KNUCKLE_PARAMETERS = "m_B,m_J,m,l_B,l_J,I_tot,I_B,I_J,I_Bz,I_Jz,m_T,h_T,g";

// overhead_crane_3d, coordinates (y, x, -alpha, beta): the bridge travels along y, the
// trolley along x on the bridge, then the rope swings about -y by alpha and about x by
// beta; the payload is a point mass at the rope's end with the rotational term
// I_p/2 (alpha'^2 + beta'^2), which a body with inertia I_p times identity gives exactly
// because the two joint axes stay orthogonal.
pinocchio::Model overhead_crane_3d(const double *p) {
  const double R = p[0], m_t = p[1], m_b = p[2], m_p = p[3], I_p = p[4], g = p[5];
  pinocchio::Model model;
  model.gravity.linear(Vector3d(0, 0, -g));
  JointIndex bridge = model.addJoint(0, pinocchio::JointModelPY(), SE3::Identity(), "y");
  model.appendBodyToJoint(bridge, point_mass(m_b, Vector3d::Zero()), SE3::Identity());
  JointIndex trolley = model.addJoint(bridge, pinocchio::JointModelPX(), SE3::Identity(), "x");
  model.appendBodyToJoint(trolley, point_mass(m_t, Vector3d::Zero()), SE3::Identity());
  JointIndex alpha = model.addJoint(trolley, pinocchio::JointModelRY(), SE3::Identity(), "alpha");
  JointIndex beta = model.addJoint(alpha, pinocchio::JointModelRX(), SE3::Identity(), "beta");
  model.appendBodyToJoint(beta, Inertia(m_p, Vector3d(0, 0, -R), I_p * Matrix3d::Identity()),
                          SE3::Identity());
  return model;
}

// double_pendulum_crane in the plane x-y of Pinocchio's frame (the file's z horizontal is
// x here, its y up is y), coordinates (z, theta1, -l1, theta2 - theta1): the rope turns
// about the plane's normal before it is paid out, so the hook's angular velocity is
// theta1', and the payload's joint is relative, so its angular velocity is theta2'. Only
// the moments about the normal ever act, so isotropic inertias state them.
pinocchio::Model double_pendulum_crane(const double *p) {
  const double M = p[0], m_h = p[1], m_p = p[2], I_h = p[3], I_p = p[4], l2 = p[5], g = p[6];
  pinocchio::Model model;
  model.gravity.linear(Vector3d(0, -g, 0));
  JointIndex trolley = model.addJoint(0, pinocchio::JointModelPX(), SE3::Identity(), "z");
  model.appendBodyToJoint(trolley, point_mass(M, Vector3d::Zero()), SE3::Identity());
  JointIndex swing = model.addJoint(trolley, pinocchio::JointModelRZ(), SE3::Identity(), "theta1");
  JointIndex rope = model.addJoint(swing, pinocchio::JointModelPY(), SE3::Identity(), "l1");
  model.appendBodyToJoint(rope, Inertia(m_h, Vector3d::Zero(), I_h * Matrix3d::Identity()),
                          SE3::Identity());
  JointIndex link = model.addJoint(rope, pinocchio::JointModelRZ(), SE3::Identity(), "theta2");
  model.appendBodyToJoint(link, Inertia(m_p, Vector3d(0, -l2, 0), I_p * Matrix3d::Identity()),
                          SE3::Identity());
  return model;
}

// knuckle_boom_crane, coordinates (alpha, -beta, beta - gamma, -phi2, phi1, -d): slew about
// z, the boom luffs about -y by beta, the jib about -y relative to the boom (the file's
// gamma is absolute), then the rope hangs from the jib tip through two cardan angles
// relative to the jib, about -y by phi2 and then about x by phi1. That order keeps the
// cardan singularity (rope along the luff axis) outside the file's domain; the other
// order would put it where the rope lies along the jib, which the domain allows.
pinocchio::Model knuckle_boom_crane(const double *p) {
  const double m_B = p[0], m_J = p[1], m = p[2], l_B = p[3], l_J = p[4], I_tot = p[5],
               I_B = p[6], I_J = p[7], I_Bz = p[8], I_Jz = p[9], m_T = p[10], h_T = p[11],
               g = p[12];
  pinocchio::Model model;
  model.gravity.linear(Vector3d(0, 0, -g));
  JointIndex tower = model.addJoint(0, pinocchio::JointModelRZ(), SE3::Identity(), "alpha");
  model.appendBodyToJoint(
      tower, Inertia(m_T, Vector3d(0, 0, -h_T / 2), Vector3d(0, 0, I_tot).asDiagonal()),
      SE3::Identity());
  JointIndex boom = model.addJoint(tower, pinocchio::JointModelRY(), SE3::Identity(), "beta");
  model.appendBodyToJoint(
      boom, Inertia(m_B, Vector3d(l_B / 2, 0, 0), Vector3d(0, I_B, I_Bz).asDiagonal()),
      SE3::Identity());
  JointIndex jib = model.addJoint(boom, pinocchio::JointModelRY(), at(l_B, 0, 0), "jib");
  model.appendBodyToJoint(
      jib, Inertia(m_J, Vector3d(l_J / 2, 0, 0), Vector3d(0, I_J, I_Jz).asDiagonal()),
      SE3::Identity());
  JointIndex radial = model.addJoint(jib, pinocchio::JointModelRY(), at(l_J, 0, 0), "phi2");
  JointIndex tangential =
      model.addJoint(radial, pinocchio::JointModelRX(), SE3::Identity(), "phi1");
  JointIndex hoist = model.addJoint(tangential, pinocchio::JointModelPZ(), SE3::Identity(), "d");
  model.appendBodyToJoint(hoist, point_mass(m, Vector3d::Zero()), SE3::Identity());
  return model;
}

template <typename Vec> void load(Vec &to, const double *from) {
  std::memcpy(to.data(), from, sizeof(double) * to.size());
}

template <typename Mat> void store(double *to, const Mat &from) {
  Eigen::Map<Eigen::MatrixXd>(to, from.rows(), from.cols()) = from;
}

// crba and the RNEA derivatives fill only the upper triangle of M
void store_symmetric(double *to, const Eigen::MatrixXd &upper) {
  Eigen::Map<Eigen::MatrixXd> m(to, upper.rows(), upper.cols());
  m.triangularView<Eigen::Upper>() = upper;
  m.triangularView<Eigen::StrictlyLower>() = upper.transpose();
}

} // namespace

extern "C" {

// `which`: 0 overhead_crane_3d, 1 double_pendulum_crane, 2 knuckle_boom_crane.
const char *crane_pin_parameters(int which) {
  switch (which) {
  case 0: return OVERHEAD_PARAMETERS;
  case 1: return DOUBLE_PENDULUM_PARAMETERS;
  case 2: return KNUCKLE_PARAMETERS;
  default: return nullptr;
  }
}

void *crane_pin_new(int which, const double *params) {
  switch (which) {
  case 0: return new (std::nothrow) Crane(overhead_crane_3d(params));
  case 1: return new (std::nothrow) Crane(double_pendulum_crane(params));
  case 2: return new (std::nothrow) Crane(knuckle_boom_crane(params));
  default: return nullptr;
  }
}

void crane_pin_free(void *crane) { delete static_cast<Crane *>(crane); }

int crane_pin_nv(const void *crane) { return static_cast<const Crane *>(crane)->model.nv; }

// M (crba), C (computeCoriolisMatrix) and g (computeGeneralizedGravity), column-major
void crane_pin_mass_coriolis_gravity(void *crane, const double *q, const double *v, double *m,
                                     double *c, double *g) {
  Crane &k = *static_cast<Crane *>(crane);
  load(k.q, q);
  load(k.v, v);
  store_symmetric(m, pinocchio::crba(k.model, k.data, k.q));
  store(c, pinocchio::computeCoriolisMatrix(k.model, k.data, k.q, k.v));
  store(g, pinocchio::computeGeneralizedGravity(k.model, k.data, k.q));
}

void crane_pin_rnea(void *crane, const double *q, const double *v, const double *a,
                    double *tau) {
  Crane &k = *static_cast<Crane *>(crane);
  load(k.q, q);
  load(k.v, v);
  load(k.w, a);
  store(tau, pinocchio::rnea(k.model, k.data, k.q, k.v, k.w));
}

void crane_pin_aba(void *crane, const double *q, const double *v, const double *tau,
                   double *ddq) {
  Crane &k = *static_cast<Crane *>(crane);
  load(k.q, q);
  load(k.v, v);
  load(k.w, tau);
  store(ddq, pinocchio::aba(k.model, k.data, k.q, k.v, k.w));
}

// q'' and its derivatives by q and v, column-major
void crane_pin_aba_derivatives(void *crane, const double *q, const double *v, const double *tau,
                               double *ddq, double *ddq_dq, double *ddq_dv) {
  Crane &k = *static_cast<Crane *>(crane);
  load(k.q, q);
  load(k.v, v);
  load(k.w, tau);
  pinocchio::computeABADerivatives(k.model, k.data, k.q, k.v, k.w);
  store(ddq, k.data.ddq);
  store(ddq_dq, k.data.ddq_dq);
  store(ddq_dv, k.data.ddq_dv);
}

// the derivatives of the inverse dynamics by q and v, column-major
void crane_pin_rnea_derivatives(void *crane, const double *q, const double *v, const double *a,
                                double *dtau_dq, double *dtau_dv) {
  Crane &k = *static_cast<Crane *>(crane);
  load(k.q, q);
  load(k.v, v);
  load(k.w, a);
  pinocchio::computeRNEADerivatives(k.model, k.data, k.q, k.v, k.w);
  store(dtau_dq, k.data.dtau_dq);
  store(dtau_dv, k.data.dtau_dv);
}

} // extern "C"
