// Plants: Jacobians through Jets against central differences, double/Jet agreement, physics
// identities, parameters by name.

#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include "rrl/plant/cart_pole.h"
#include "rrl/plant/jacobian.h"
#include "rrl/plant/jacobian_check.h"
#include "rrl/plant/pendulum.h"
#include "rrl/plant/rk4.h"
#include "rrl/reward/costs.h"
#include "test_util.h"

namespace rrl {
namespace {

using rrl::testing::MatricesNear;

// The library's check (rrl/plant/jacobian_check.h): the Jets' f is the double f bit for bit,
// and the Jacobians equal central differences with h = 1e-6 to kJacobianTolerance = 1e-7 (on
// these plants, whose third derivatives are O(10): truncation ~1e-11, rounding ~1e-9).
template <class Plant>
void ExpectJacobiansMatchFiniteDifferences(const Plant& plant, const plant::StateOf<Plant>& x,
                                           const plant::ControlOf<Plant>& u,
                                           const plant::DisturbanceOf<Plant>& w) {
  const plant::JacobianCheck check = plant::check_jacobians<Plant>(plant, {{x, u, w}});
  EXPECT_TRUE(check.passed()) << check.summary() << " at x = " << x.transpose();
}

// The check can fail: a plant whose Jet path differs from its double path in the value (a
// branch on the scalar type) and one whose derivative is wrong (a kink hidden from the Jets).
struct ValueBranchPlant {
  static constexpr int kStates = 1, kControls = 1, kDisturbances = 1;
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    xdot[0] = x[0] + u[0] + w[0] + (std::is_same_v<T, double> ? 0.0 : 1e-12);
  }
};
struct WrongDerivativePlant {
  static constexpr int kStates = 1, kControls = 1, kDisturbances = 1;
  template <class T>
  void operator()(const T* x, const T* u, const T* w, T* xdot) const {
    if constexpr (std::is_same_v<T, double>)
      xdot[0] = 2.0 * x[0] + u[0] + w[0];
    else  // the same value, but the Jets see the slope 1, not 2
      xdot[0] = x[0] + T(x[0].a) + u[0] + w[0];
  }
};
TEST(JacobianCheck, CatchesAValueBranchAndAWrongDerivative) {
  using V = Eigen::Matrix<double, 1, 1>;
  const auto branch = plant::check_jacobians<ValueBranchPlant>({}, {{V(0.5), V(0.1), V(0.0)}});
  EXPECT_FALSE(branch.passed());
  EXPECT_EQ(branch.value_mismatches.size(), 1u);
  const auto wrong = plant::check_jacobians<WrongDerivativePlant>({}, {{V(0.5), V(0.1), V(0.0)}});
  EXPECT_TRUE(wrong.value_mismatches.empty());
  EXPECT_NEAR(wrong.worst_difference, 0.5, 1e-6);  // |1 - 2| / max(1, 2)
  EXPECT_EQ(wrong.worst_column, 0);
  EXPECT_FALSE(wrong.passed());
}

TEST(PendulumJacobian, MatchesCentralDifferences) {
  plant::Pendulum p;
  p.mu = 0.3;
  p.m = 1.7;
  for (double theta : {0.0, 0.4, -2.5, 3.1, 9.0}) {
    for (double rate : {0.0, -1.3, 4.0}) {
      ExpectJacobiansMatchFiniteDifferences(p, Eigen::Vector2d(theta, rate),
                                            Eigen::Matrix<double, 1, 1>(0.7),
                                            Eigen::Matrix<double, 1, 1>(-0.2));
    }
  }
}

TEST(PendulumJacobian, InputGainIsOneOverMassLengthSquared) {
  plant::Pendulum p;
  p.m = 2.0;
  p.l = 0.5;
  const auto jac =
      plant::plant_jacobians(p, Eigen::Vector2d(1.0, 2.0), Eigen::Matrix<double, 1, 1>(3.0),
                             Eigen::Matrix<double, 1, 1>(0.0));
  EXPECT_EQ(jac.dfdu(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(jac.dfdu(1, 0), 1.0 / (p.m * p.l * p.l));  // (A.2)
  EXPECT_EQ(jac.dfdw(0, 0), 0.0);
  EXPECT_EQ(jac.dfdw(1, 0), 1.0);
  // ∂θ̈/∂θ = (g/l) cos θ, ∂θ̈/∂θ̇ = -μ/(m l²)
  EXPECT_NEAR(jac.dfdx(1, 0), p.g / p.l * std::cos(1.0), 1e-14);
  EXPECT_NEAR(jac.dfdx(1, 1), -p.mu / (p.m * p.l * p.l), 1e-14);
}

TEST(PendulumPhysics, EquilibriaAtUprightAndHanging) {
  plant::Pendulum p;
  const Eigen::Matrix<double, 1, 1> zero(0.0);
  EXPECT_EQ(plant::flow(p, Eigen::Vector2d(0.0, 0.0), zero, zero).norm(), 0.0);
  // sin(π) in double is 1.2e-16, not 0.
  EXPECT_LT(plant::flow(p, Eigen::Vector2d(reward::kPi, 0.0), zero, zero).norm(), 1e-14);
  // Holding torque at θ: T = -m g l sin θ.
  const double theta = 0.6;
  const Eigen::Matrix<double, 1, 1> hold(-p.m * p.g * p.l * std::sin(theta));
  EXPECT_LT(plant::flow(p, Eigen::Vector2d(theta, 0.0), hold, zero).norm(), 1e-14);
}

TEST(PendulumPhysics, Rk4ConservesEnergyWithoutFriction) {
  // E = ½ m l² θ̇² + m g l cos θ is conserved when μ = 0, u = w = 0. RK4's global error with
  // Δt = 0.01 s over 20 s of large swings (θ(0) = 2.5 rad) is O(Δt⁴) ≈ 1e-8 relative per unit
  // time; we allow 1e-6 relative drift over the trial.
  constexpr double kEnergyDriftTolerance = 1e-6;
  plant::Pendulum p;
  p.mu = 0.0;
  auto energy = [&](const Eigen::Vector2d& x) {
    return 0.5 * p.m * p.l * p.l * x[1] * x[1] + p.m * p.g * p.l * std::cos(x[0]);
  };
  Eigen::Vector2d x(2.5, 0.0);
  const double e0 = energy(x);
  const Eigen::Matrix<double, 1, 1> zero(0.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    x = plant::rk4_step(p, x, zero, zero, plant::kPaperTimeStep);
    worst = std::max(worst, std::abs(energy(x) - e0) / std::abs(e0));
  }
  EXPECT_LT(worst, kEnergyDriftTolerance);
}

TEST(Rk4, MatchesMatrixExponentialOnTheLinearPendulum) {
  // One RK4 step of a linear system is the 4th-order Taylor polynomial of exp(AΔt): the local
  // error is (AΔt)⁵/120 ≈ (3.1·0.01)⁵/120 ≈ 3e-10 relative.
  constexpr double kOneStepTolerance = 1e-9;
  plant::LinearPendulum lp;
  const Eigen::Matrix2d A = lp.A();
  Eigen::Matrix2d expm = Eigen::Matrix2d::Identity(), term = Eigen::Matrix2d::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * A * plant::kPaperTimeStep / k;
    expm += term;
  }
  const Eigen::Vector2d x0(0.3, -0.2);
  const Eigen::Matrix<double, 1, 1> zero(0.0);
  EXPECT_TRUE(MatricesNear(plant::rk4_step(lp, x0, zero, zero, plant::kPaperTimeStep), expm * x0,
                           kOneStepTolerance));
}

TEST(LinearPendulum, JacobiansAreTheMatricesOfB1) {
  plant::LinearPendulum lp;
  lp.m = 1.3;
  lp.mu = 0.2;
  const auto jac =
      plant::plant_jacobians(lp, Eigen::Vector2d(0.1, 0.2), Eigen::Matrix<double, 1, 1>(0.3),
                             Eigen::Matrix<double, 1, 1>(0.4));
  EXPECT_TRUE(MatricesNear(jac.dfdx, lp.A(), 1e-15));
  EXPECT_TRUE(MatricesNear(jac.dfdu, lp.B1(), 1e-15));
  EXPECT_TRUE(MatricesNear(jac.dfdw, lp.B2(), 1e-15));
  // and they are the nonlinear pendulum's Jacobians at upright
  plant::Pendulum p;
  p.m = lp.m;
  p.mu = lp.mu;
  const auto at_top =
      plant::plant_jacobians(p, Eigen::Vector2d(0.0, 0.0), Eigen::Matrix<double, 1, 1>(0.0),
                             Eigen::Matrix<double, 1, 1>(0.0));
  EXPECT_TRUE(MatricesNear(at_top.dfdx, lp.A(), 1e-15));
  EXPECT_TRUE(MatricesNear(at_top.dfdu, lp.B1(), 1e-15));
  ExpectJacobiansMatchFiniteDifferences(lp, Eigen::Vector2d(0.1, -0.4),
                                        Eigen::Matrix<double, 1, 1>(1.0),
                                        Eigen::Matrix<double, 1, 1>(0.5));
}

TEST(CartPoleJacobian, MatchesCentralDifferencesOnBothSidesOfTheFrictionKink) {
  plant::CartPole cp;
  cp.mu_c = 0.5;  // make the Coulomb term visible
  cp.mu_p = 0.01;
  const Eigen::Matrix<double, 1, 1> force(3.0);
  const Eigen::Vector2d w(0.2, -0.1);
  for (double v : {-0.7, -1e-3, 1e-3, 0.7}) {  // both sides of sgn(ẋ)
    for (double theta : {0.0, 0.5, -2.0, reward::kPi}) {
      ExpectJacobiansMatchFiniteDifferences(cp, Eigen::Vector4d(0.3, v, theta, 1.2), force, w);
    }
  }
}

TEST(CartPoleJacobian, ExactCartInputGainDiffersFromPrintedC5) {
  plant::CartPole cp;
  const double total = cp.mc + cp.mp;
  for (double theta : {0.0, 0.7, 2.0}) {
    const auto jac =
        plant::plant_jacobians(cp, Eigen::Vector4d(0.0, 0.5, theta, 0.3),
                               Eigen::Matrix<double, 1, 1>(0.0), Eigen::Vector2d::Zero());
    const double c = std::cos(theta);
    // ∂θ̈/∂F = -cosθ/(mc+mp) / (l (4/3 - mp cos²θ/(mc+mp)))   (row 4 of C.5, correct as printed)
    const double dtheta = -c / total / (cp.l * (4.0 / 3.0 - cp.mp * c * c / total));
    EXPECT_NEAR(jac.dfdu(3, 0), dtheta, 1e-14);
    // ∂ẍ/∂F = (1 - mp l cosθ ∂θ̈/∂F)/(mc+mp) (docs/PAPER_NOTES.md#cart-pole-input-gain)
    const double dcart = (1.0 - cp.mp * cp.l * c * dtheta) / total;
    EXPECT_NEAR(jac.dfdu(1, 0), dcart, 1e-14);
    if (std::abs(c) > 0.1) {
      EXPECT_GT(std::abs(jac.dfdu(1, 0) - 1.0 / total), 1e-3) << theta;
    }
    // rows 1 and 3 of the gain are 0, not v and θ̇ as printed
    EXPECT_EQ(jac.dfdu(0, 0), 0.0);
    EXPECT_EQ(jac.dfdu(2, 0), 0.0);
  }
  // at θ = 0 the printed row is 7% off: 0.9091 against 0.9756
  const auto top = plant::plant_jacobians(
      cp, Eigen::Vector4d::Zero(), Eigen::Matrix<double, 1, 1>(0.0), Eigen::Vector2d::Zero());
  EXPECT_NEAR(top.dfdu(1, 0), 0.97561, 1e-5);
}

TEST(CartPolePhysics, UprightAtRestIsAnEquilibriumAndDisturbancesEnterAsB2) {
  plant::CartPole cp;
  const Eigen::Vector4d rest(0.5, 0.0, 0.0, 0.0);
  EXPECT_EQ(plant::flow(cp, rest, Eigen::Matrix<double, 1, 1>(0.0), Eigen::Vector2d::Zero()).norm(),
            0.0);
  const auto jac =
      plant::plant_jacobians(cp, Eigen::Vector4d(0.1, 0.4, 1.0, -2.0),
                             Eigen::Matrix<double, 1, 1>(1.0), Eigen::Vector2d(0.3, 0.1));
  Eigen::Matrix<double, 4, 2> b2;
  b2 << 0, 0, 1, 0, 0, 0, 0, 1;  // (C.6)
  EXPECT_TRUE(MatricesNear(jac.dfdw, b2, 0.0));
}

TEST(Parameters, ByNameWithValidation) {
  plant::Pendulum p;
  plant::set_parameter(p, "m", 3.0);
  EXPECT_EQ(p.m, 3.0);
  EXPECT_EQ(plant::get_parameter(p, "mu"), 0.01);
  EXPECT_THROW(plant::set_parameter(p, "m", 0.0), std::invalid_argument);
  EXPECT_THROW(plant::set_parameter(p, "l", -1.0), std::invalid_argument);
  EXPECT_THROW(plant::set_parameter(p, "mu", std::nan("")), std::invalid_argument);
  EXPECT_THROW(plant::set_parameter(p, "mass", 1.0), std::invalid_argument);
  EXPECT_EQ(p.m, 3.0);                 // unchanged by the failed calls
  plant::set_parameter(p, "mu", 0.0);  // zero friction is allowed
  plant::CartPole cp;
  plant::set_parameter(cp, "mp", 0.35);
  EXPECT_EQ(cp.mp, 0.35);
  EXPECT_THROW(plant::set_parameter(cp, "mc", -1.0), std::invalid_argument);
  try {
    plant::set_parameter(cp, "m", 1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: mc, mp"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rrl
