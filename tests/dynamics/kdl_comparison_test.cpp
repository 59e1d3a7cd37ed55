// fbv's double dynamics against Orocos KDL on random trees and chains (mixed revolute and
// prismatic joints, oblique axes, rotated joint frames, coordinates permuted).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <kdl/chaindynparam.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>

#include "boxes.hpp"
#include "fbv/dynamics/coriolis.hpp"
#include "fbv/dynamics/crba.hpp"
#include "fbv/dynamics/gravity.hpp"
#include "fbv/dynamics/rnea.hpp"
#include "kdl_model.hpp"
#include "random_model.hpp"

namespace fbv::test {
namespace {

constexpr int kModels = 20;
constexpr int kStatesPerModel = 50;  // 1000 states per comparison
constexpr double kTolerance = 1e-9;

struct State {
  Eigen::VectorXd q, qd, qdd;
};

State random_state(RandomModelGenerator& gen, int nq) {
  return {gen.vector(nq, M_PI), gen.vector(nq, 2.0), gen.vector(nq, 5.0)};
}

void report(const char* what, double worst) {
  std::cout << "[ kdl      ] worst relative error of " << what << " vs KDL: " << worst << "\n";
  ::testing::Test::RecordProperty(what, std::to_string(worst));
}

// Generalized forces from KDL's tree RNEA for gravity `gravity`.
Eigen::VectorXd kdl_tree_rnea(const ModelTpl<double>& model, const KDL::Tree& tree,
                              const Eigen::Vector3d& gravity, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) {
  KDL::TreeIdSolver_RNE solver(tree, to_kdl(gravity));
  KDL::JntArray torques(model.nq());
  EXPECT_EQ(solver.CartToJnt(to_kdl_joints(model, q), to_kdl_joints(model, qd),
                             to_kdl_joints(model, qdd), KDL::WrenchMap(), torques),
            0);
  return from_kdl_joints(model, torques);
}

TEST(DynamicsVsKdl, MassMatrixOfChainsMatchesChainDynParam) {
  RandomModelGenerator gen(101);
  double worst = 0.0;
  for (int m = 0; m < kModels; ++m) {
    const ModelTpl<double> model = gen.model({.nq = 7, .chain = true}).cast<double>();
    DataTpl<double> data(model);
    const KDL::Chain chain = to_kdl_chain(model);  // ChainDynParam keeps a reference
    KDL::ChainDynParam dyn(chain, to_kdl(model.gravity));
    for (int s = 0; s < kStatesPerModel; ++s) {
      const Eigen::VectorXd q = gen.vector(model.nq(), M_PI);
      KDL::JntSpaceInertiaMatrix kdl_h(model.nq());
      ASSERT_EQ(dyn.JntToMass(to_kdl_joints(model, q), kdl_h), 0);
      Eigen::MatrixXd reference(model.nq(), model.nq());
      for (int i = 0; i < model.nq(); ++i)
        for (int j = 0; j < model.nq(); ++j)
          reference(model.joints[i].coordinate, model.joints[j].coordinate) = kdl_h(i, j);
      worst = std::max(worst, relative_error(mass_matrix(model, data, q), reference));
    }
  }
  report("H (chains, ChainDynParam::JntToMass)", worst);
  EXPECT_LT(worst, kTolerance);
}

// KDL has no tree mass matrix: column j of H is the RNEA's torque for qdd = e_j, qd = 0, no
// gravity.
TEST(DynamicsVsKdl, MassMatrixOfTreesMatchesTreeRnea) {
  RandomModelGenerator gen(102);
  double worst = 0.0;
  for (int m = 0; m < kModels; ++m) {
    const ModelTpl<double> model = gen.model({.nq = 7}).cast<double>();
    DataTpl<double> data(model);
    const KDL::Tree tree = to_kdl_tree(model);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
    for (int s = 0; s < kStatesPerModel; ++s) {
      const Eigen::VectorXd q = gen.vector(model.nq(), M_PI);
      Eigen::MatrixXd reference(model.nq(), model.nq());
      for (int j = 0; j < model.nq(); ++j)
        reference.col(j) = kdl_tree_rnea(model, tree, Eigen::Vector3d::Zero(), q, zero,
                                         Eigen::VectorXd::Unit(model.nq(), j));
      worst = std::max(worst, relative_error(mass_matrix(model, data, q), reference));
    }
  }
  report("H (trees, TreeIdSolver_RNE columns)", worst);
  EXPECT_LT(worst, kTolerance);
}

TEST(DynamicsVsKdl, RneaGravityAndCoriolisOfTreesMatchTreeIdSolver) {
  RandomModelGenerator gen(103);
  double worst_tau = 0.0, worst_g = 0.0, worst_cqd = 0.0;
  for (int m = 0; m < kModels; ++m) {
    const ModelTpl<double> model = gen.model({.nq = 7}).cast<double>();
    DataTpl<double> data(model);
    const KDL::Tree tree = to_kdl_tree(model);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nq());
    for (int s = 0; s < kStatesPerModel; ++s) {
      const State x = random_state(gen, model.nq());
      worst_tau = std::max(
          worst_tau, relative_error(rnea(model, data, x.q, x.qd, x.qdd),
                                    kdl_tree_rnea(model, tree, model.gravity, x.q, x.qd, x.qdd)));
      worst_g = std::max(
          worst_g, relative_error(gravity_vector(model, data, x.q),
                                  kdl_tree_rnea(model, tree, model.gravity, x.q, zero, zero)));
      worst_cqd = std::max(
          worst_cqd,
          relative_error(coriolis_times_velocity(model, data, x.q, x.qd),
                         kdl_tree_rnea(model, tree, Eigen::Vector3d::Zero(), x.q, x.qd, zero)));
    }
  }
  report("tau (trees, TreeIdSolver_RNE)", worst_tau);
  report("g (trees, TreeIdSolver_RNE)", worst_g);
  report("C(q,qd)qd (trees, TreeIdSolver_RNE)", worst_cqd);
  EXPECT_LT(worst_tau, kTolerance);
  EXPECT_LT(worst_g, kTolerance);
  EXPECT_LT(worst_cqd, kTolerance);
}

TEST(DynamicsVsKdl, GravityAndCoriolisOfChainsMatchChainDynParam) {
  RandomModelGenerator gen(104);
  double worst_g = 0.0, worst_cqd = 0.0;
  for (int m = 0; m < kModels; ++m) {
    const ModelTpl<double> model = gen.model({.nq = 7, .chain = true}).cast<double>();
    DataTpl<double> data(model);
    const KDL::Chain chain = to_kdl_chain(model);  // ChainDynParam keeps a reference
    KDL::ChainDynParam dyn(chain, to_kdl(model.gravity));
    for (int s = 0; s < kStatesPerModel; ++s) {
      const State x = random_state(gen, model.nq());
      KDL::JntArray kdl_g(model.nq()), kdl_cqd(model.nq());
      ASSERT_EQ(dyn.JntToGravity(to_kdl_joints(model, x.q), kdl_g), 0);
      ASSERT_EQ(dyn.JntToCoriolis(to_kdl_joints(model, x.q), to_kdl_joints(model, x.qd), kdl_cqd),
                0);
      worst_g = std::max(
          worst_g, relative_error(gravity_vector(model, data, x.q), from_kdl_joints(model, kdl_g)));
      worst_cqd =
          std::max(worst_cqd, relative_error(coriolis_times_velocity(model, data, x.q, x.qd),
                                             from_kdl_joints(model, kdl_cqd)));
    }
  }
  report("g (chains, ChainDynParam::JntToGravity)", worst_g);
  report("C(q,qd)qd (chains, ChainDynParam::JntToCoriolis)", worst_cqd);
  EXPECT_LT(worst_g, kTolerance);
  EXPECT_LT(worst_cqd, kTolerance);
}

}  // namespace
}  // namespace fbv::test
