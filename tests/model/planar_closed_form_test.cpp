// The shipped planar model (models/planar) against the paper's Appendix I closed forms, built
// from the Table I values: H, raw and effective g, dg/dx, C(x,xd)xd (with erratum 1 of
// docs/method.md: C_42 = C_43 = a_10 sin(q_B)(qd_R + qd_A)), K_s and B_s at random states of the
// domain. The URDF-derived dynamics and the hand-derived formulas are independent, so agreement
// checks the model file, the loader and the dynamics at once.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/gravity_jacobian.hpp"
#include "fbv/dynamics/mass_matrix_derivatives.hpp"
#include "fbv/dynamics/robot_quantities.hpp"
#include "test_models.hpp"

namespace fbv::test {
namespace {

constexpr int kStates = 1000;
constexpr double kTolerance = 1e-10;

// Appendix I's constants a_1 .. a_26 (a[0] unused, so that a[i] reads as a_i) from Table I.
// a_18 = a_1 L_offset needs L_offset, which Table I does not give; it enters no expression
// (erratum 7), so it stays unset.
std::array<double, 27> appendix_constants() {
  const double k = 124.7, b = 56.2, L = 2.01, g = 9.81;
  const double m_R = 43.5, m_A = 9.5, m_B = 5.0;
  const double I_Rzz = 32e-3, I_Azz = 4.3e-3, I_Bzz = 6.1e-3;
  const double L_A = 0.25, L_Acm = 0.20, L_Bcm = 0.14;
  std::array<double, 27> a{};
  a[1] = k, a[2] = b, a[3] = I_Bzz, a[4] = (m_A + m_B + m_R) * g, a[5] = m_A + m_B + m_R;
  a[6] = m_B * L_Bcm, a[7] = m_A * L_Acm, a[8] = m_A * g * L_Acm, a[9] = m_B * g;
  a[10] = m_B * L_A * L_Bcm, a[11] = I_Azz + I_Bzz + m_A * L_Acm * L_Acm;
  a[12] = L_A * L_A + L_Bcm * L_Bcm, a[13] = L_A * L_Bcm;
  a[14] = I_Azz + a[3] + I_Rzz + m_A * L_Acm * L_Acm, a[15] = m_B * g * L_Bcm;
  a[16] = a[3] + m_B * L_Bcm * L_Bcm, a[17] = m_B * L_A, a[19] = L_A * a[9], a[20] = a[2] * L;
  a[21] = a[1] * L, a[22] = L_Bcm * a[9], a[23] = m_B * a[12], a[24] = L_Bcm * a[6];
  a[25] = a[1] * L * L, a[26] = a[2] * L * L;
  return a;
}

const std::array<double, 27> a = appendix_constants();

// Appendix I with x = [y_r, q_R, q_A, q_B] (paper index i is entry i - 1 here).
struct ClosedForm {
  double s_B, c_B, s_AR, c_AR, s_ABR, c_ABR;  // sin, cos of q_B, q_A + q_R, q_A + q_B + q_R

  explicit ClosedForm(const Eigen::VectorXd& x)
      : s_B(std::sin(x[3])), c_B(std::cos(x[3])), s_AR(std::sin(x[2] + x[1])), c_AR(std::cos(x[2] + x[1])),
        s_ABR(std::sin(x[2] + x[3] + x[1])), c_ABR(std::cos(x[2] + x[3] + x[1])) {}

  Eigen::Matrix4d H() const {
    const double h12 = (a[7] + a[17]) * c_AR + a[6] * c_ABR, h14 = a[6] * c_ABR;
    const double h22 = a[14] + a[23] + 2 * a[10] * c_B, h23 = a[11] + a[23] + 2 * a[10] * c_B;
    const double h24 = a[3] + a[24] + a[10] * c_B;
    Eigen::Matrix4d h;
    h << a[5], h12, h12, h14,
         h12, h22, h23, h24,
         h12, h23, h23, h24,
         h14, h24, h24, a[16];
    return h;
  }

  // g_1 = 0: the spring preload cancels the weight (Appendix II); the raw dP_g/dy_r is a_4.
  Eigen::Vector4d effective_g() const {
    const double g2 = (a[8] + a[19]) * c_AR + a[22] * c_ABR;
    return {0.0, g2, g2, a[15] * c_ABR};
  }
  Eigen::Vector4d raw_g() const { return effective_g() + Eigen::Vector4d(a[4], 0, 0, 0); }

  // Differentiating g above.
  Eigen::Matrix4d dg_dx() const {
    const double d2 = -(a[8] + a[19]) * s_AR - a[22] * s_ABR, d2_B = -a[22] * s_ABR, d4 = -a[15] * s_ABR;
    Eigen::Matrix4d j;
    j << 0, 0, 0, 0,
         0, d2, d2, d2_B,
         0, d2, d2, d2_B,
         0, d4, d4, d4;
    return j;
  }

  Eigen::Matrix4d C(const Eigen::VectorXd& xd) const {
    const double qd_R = xd[1], qd_A = xd[2], qd_B = xd[3], qd_ABR = qd_A + qd_B + qd_R;
    const double c12 = -a[6] * s_ABR * qd_ABR - (a[7] + a[17]) * s_AR * (qd_A + qd_R);
    const double c14 = -a[6] * s_ABR * qd_ABR;
    const double c22 = -a[10] * s_B * qd_B, c24 = -a[10] * s_B * qd_ABR;
    const double c42 = a[10] * s_B * (qd_R + qd_A);  // erratum 1 (printed: qd_A + qd_B)
    Eigen::Matrix4d c;
    c << 0, c12, c12, c14,
         0, c22, c22, c24,
         0, c22, c22, c24,
         0, c42, c42, 0;
    return c;
  }

  // (65) and B_s; q_R is x[1].
  static Eigen::Matrix2d K_s(const Eigen::VectorXd& x) {
    const double q = x[1];
    return Eigen::Vector2d(2 * a[1], a[25] / 2 * (1 - 0.6369 * q * q + 0.0939 * q * q * q * q)).asDiagonal();
  }
  static Eigen::Matrix2d B_s(const Eigen::VectorXd& x) {
    const double c = std::cos(x[1]);
    return Eigen::Vector2d(2 * a[2], a[26] / 2 * c * c).asDiagonal();
  }
};

class PlanarClosedForm : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = new RobotModel(load_robot_model(shipped_model("planar/model.yaml"))); }
  static void TearDownTestSuite() { delete robot_; }
  static RobotModel* robot_;
};
RobotModel* PlanarClosedForm::robot_ = nullptr;

TEST_F(PlanarClosedForm, CoordinatesAreAppendixOrder) {
  std::vector<std::string> names;
  for (const auto& c : robot_->coordinates) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"y_r", "q_R", "q_A", "q_B"}));
  EXPECT_EQ(robot_->n_passive, 2);
  EXPECT_NEAR(robot_->total_mass.midpoint(), a[5], 1e-12);
}

TEST_F(PlanarClosedForm, DynamicsAndSuspensionMatchAppendixI) {
  const ModelTpl<double> rigid = robot_->rigid.cast<double>();
  DataTpl<double> data(rigid);
  StateSampler sampler(*robot_, 2021);
  std::map<std::string, double> worst;
  auto compare = [&worst](const std::string& what, const auto& fbv, const auto& paper) {
    const double e = relative_error(fbv, paper);
    worst[what] = std::max(worst[what], e);
    return e;
  };
  for (int s = 0; s < kStates; ++s) {
    const Eigen::VectorXd x = sampler.state(), xd = sampler.velocity(3.0);
    const ClosedForm paper(x);
    const Eigen::VectorXd x_p = x.head(2);
    ASSERT_LE(compare("H", mass_matrix(rigid, data, x), paper.H()), kTolerance) << x.transpose();
    ASSERT_LE(compare("raw g", gravity_vector(rigid, data, x), paper.raw_g()), kTolerance) << x.transpose();
    ASSERT_LE(compare("effective g", effective_gravity(*robot_, rigid, x), paper.effective_g()), kTolerance)
        << x.transpose();
    ASSERT_LE(compare("dg/dx", gravity_jacobian(rigid, x), paper.dg_dx()), kTolerance) << x.transpose();
    ASSERT_LE(compare("C(x,xd)xd", coriolis_times_velocity(rigid, data, x, xd), paper.C(xd) * xd), kTolerance)
        << "x = " << x.transpose() << ", xd = " << xd.transpose();
    ASSERT_LE(compare("K_s", suspension_stiffness(*robot_, x_p), ClosedForm::K_s(x)), kTolerance) << x.transpose();
    ASSERT_LE(compare("B_s", suspension_damping(*robot_, x_p), ClosedForm::B_s(x)), kTolerance) << x.transpose();
  }
  for (const auto& [what, e] : worst) report_worst("planar " + what + " vs Appendix I", e);
}

// Erratum 1 itself: with the corrected C_42 = C_43, dH/dt - 2C is skew-symmetric (the property
// the Lyapunov argument uses); with the printed a_10 sin(q_B)(qd_A + qd_B) its symmetric part is
// 2 a_10 sin(q_B)(qd_B - qd_R) in entries (2, 4), (3, 4), far from rounding.
TEST_F(PlanarClosedForm, Erratum1CorrectedCMakesHdotMinus2CSkewSymmetric) {
  const ModelTpl<double> rigid = robot_->rigid.cast<double>();
  StateSampler sampler(*robot_, 1);
  double corrected_worst = 0.0, printed_worst = 0.0;
  for (int s = 0; s < 100; ++s) {
    const Eigen::VectorXd x = sampler.state(), xd = sampler.velocity(3.0);
    Eigen::Matrix4d H_dot = Eigen::Matrix4d::Zero();
    const std::vector<Eigen::MatrixXd> dH = mass_matrix_derivatives(rigid, x);
    for (int k = 0; k < 4; ++k) H_dot += dH[k] * xd[k];
    const ClosedForm paper(x);
    const Eigen::Matrix4d corrected = paper.C(xd);
    Eigen::Matrix4d printed = corrected;
    printed(3, 1) = printed(3, 2) = a[10] * paper.s_B * (xd[2] + xd[3]);
    const auto asymmetry = [&H_dot](const Eigen::Matrix4d& C) {
      const Eigen::Matrix4d N = H_dot - 2 * C;
      return (N + N.transpose()).cwiseAbs().maxCoeff() / H_dot.cwiseAbs().maxCoeff();
    };
    corrected_worst = std::max(corrected_worst, asymmetry(corrected));
    printed_worst = std::max(printed_worst, asymmetry(printed));
  }
  report_worst("planar Hdot - 2C symmetric part, corrected C", corrected_worst);
  report_worst("planar Hdot - 2C symmetric part, printed C", printed_worst);
  EXPECT_LE(corrected_worst, kTolerance);
  EXPECT_GT(printed_worst, 1e-2);
}

}  // namespace
}  // namespace fbv::test
