// The quasi-Newton update of the fluid coupling (solver/load_update.hpp) against a linear
// added-mass model with a known answer: a body of mass m in a fluid that resists its
// acceleration a = Q / m with the added-mass matrix M_a and pushes it with a constant B, so the
// hydrodynamic load is H = B - M_a a and the converged load Q* = (I + M_a / m)^-1 (B + m g).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <vector>

#include "sisph/solver/load_update.hpp"

namespace {

struct AddedMassModel {
  double m;
  Eigen::Matrix3d added;  ///< M_a (2D: two forces and a torque, scaled alike)
  Eigen::Vector3d push;   ///< B + m g
  /// The scaled residual R = (H + m g - Q) / m of the scaled guess y = Q / m.
  [[nodiscard]] Eigen::Vector3d residual(const Eigen::Vector3d& y) const {
    const Eigen::Vector3d q = m * y;
    return (push - added * y - q) / m;
  }
  [[nodiscard]] Eigen::Vector3d answer() const {
    return (Eigen::Matrix3d::Identity() + added / m).lu().solve(push) / m;
  }
};

/// Iterates from y until the residual is below tol; returns the residual evaluations.
int converge(sisph::LoadUpdate& u, const AddedMassModel& model, Eigen::Vector3d& y, double tol) {
  u.begin_step();
  for (int evals = 1; evals <= 100; ++evals) {
    const Eigen::Vector3d r = model.residual(y);
    if (r.lpNorm<Eigen::Infinity>() <= tol) return evals;
    std::vector<double> yv(y.data(), y.data() + 3), rv(r.data(), r.data() + 3);
    const auto next = u.next(yv, rv);
    y = Eigen::Vector3d(next[0], next[1], next[2]);
  }
  return 101;
}

AddedMassModel light_body(double ratio) {
  // A body whose added mass is `ratio` times its own, with coupling between heave and roll.
  AddedMassModel model{2.0, Eigen::Matrix3d::Zero(), Eigen::Vector3d(0.3, 9.81, -0.2)};
  model.added << 1.0, 0.1, 0.0, 0.1, 1.2, 0.15, 0.0, 0.15, 0.8;
  model.added *= ratio * model.m;
  return model;
}

TEST(LoadUpdate, ExactAfterAsManySecantsAsUnknowns) {
  for (double ratio : {0.5, 2.0, 10.0}) {
    const auto model = light_body(ratio);
    sisph::LoadUpdate u;
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    // One relaxed step, then one secant an iteration: exact at the third secant.
    const int evals = converge(u, model, y, 1e-10);
    EXPECT_LE(evals, 5) << "added mass " << ratio << " m";
    EXPECT_LT((y - model.answer()).norm(), 1e-9 * model.answer().norm()) << ratio;
  }
}

TEST(LoadUpdate, PlainRelaxationDivergesForALightBodyWhereTheUpdateConverges) {
  // The fixed point y <- y + R(y) alone (force, then move) diverges once M_a > m.
  const auto model = light_body(10.0);
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  for (int i = 0; i < 20; ++i) y += model.residual(y);
  EXPECT_GT((y - model.answer()).norm(), 1e3 * model.answer().norm());
  sisph::LoadUpdate u;
  Eigen::Vector3d z = Eigen::Vector3d::Zero();
  EXPECT_LE(converge(u, model, z, 1e-10), 5);
}

TEST(LoadUpdate, SecantsKeptOverStepsSolveTheNextStepAtOnce) {
  auto model = light_body(4.0);
  sisph::LoadUpdate u;
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  converge(u, model, y, 1e-12);
  EXPECT_EQ(u.secants(), 3u);  // as many as unknowns: the linear map is known
  // The next step: another push (the body has moved), the same added mass.
  model.push = Eigen::Vector3d(-0.1, 9.5, 0.4);
  const int evals = converge(u, model, y, 1e-10);
  EXPECT_LE(evals, 2);
  EXPECT_LT((y - model.answer()).norm(), 1e-9 * model.answer().norm());
}

TEST(LoadUpdate, PackUnpackContinuesBitForBit) {
  auto model = light_body(3.0);
  sisph::LoadUpdate a;
  Eigen::Vector3d y = Eigen::Vector3d::Zero();
  converge(a, model, y, 1e-12);
  std::vector<double> packed;
  a.pack(packed);
  sisph::LoadUpdate b;
  const double* s = packed.data();
  b.unpack(s, packed.data() + packed.size(), 3);
  EXPECT_EQ(s, packed.data() + packed.size());
  model.push = Eigen::Vector3d(0.2, 9.0, 0.1);
  Eigen::Vector3d ya = y, yb = y;
  converge(a, model, ya, 1e-13);
  converge(b, model, yb, 1e-13);
  EXPECT_EQ(ya, yb);
  std::vector<double> bad(packed);
  bad[1] = 2.5;  // not a whole secant count
  s = bad.data();
  EXPECT_ANY_THROW(b.unpack(s, bad.data() + bad.size(), 3));
  s = packed.data();  // short
  EXPECT_ANY_THROW(b.unpack(s, packed.data() + packed.size() - 1, 3));
}

}  // namespace
