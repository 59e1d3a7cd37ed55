// Random rigid-body models and states for the dynamics tests.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

#include "fbv/core/interval.hpp"
#include "fbv/core/rounding.hpp"
#include "fbv/model/rigid_body_model.hpp"

namespace fbv::test {

struct RandomModelOptions {
  int nq = 7;
  bool chain = false;  // parent of joint i is i − 1; otherwise a random branching tree
  // Every constant c becomes [c − r|c|, c + r|c|] (with r = this), or a point when r = 0.
  double constant_relative_radius = 0.0;
};

class RandomModelGenerator {
 public:
  explicit RandomModelGenerator(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

  Model model(const RandomModelOptions& options) {
    radius_ = options.constant_relative_radius;
    Model m;
    std::vector<int> coordinates(options.nq);
    std::iota(coordinates.begin(), coordinates.end(), 0);
    if (chance(0.5)) std::shuffle(coordinates.begin(), coordinates.end(), rng_);
    // A tree with at least one branch point (a chain has none by definition).
    do {
      m.joints.clear();
      for (int i = 0; i < options.nq; ++i) m.joints.push_back(joint(i, options, coordinates[i]));
    } while (!options.chain && options.nq > 2 && !branches(m));
    for (int i = 0; i < options.nq; ++i) m.bodies.push_back(body());
    const Eigen::Vector3d gravity =
        chance(0.5) ? Eigen::Vector3d(0.0, 0.0, -9.81) : Eigen::Vector3d(unit_vector() * 9.81);
    m.gravity = enclose(gravity);
    return m;
  }

  // A configuration (or velocity, acceleration) with each entry in [-scale, scale].
  Eigen::VectorXd vector(int n, double scale) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x[i] = uniform(-scale, scale);
    return x;
  }

  Eigen::Vector3d unit_vector() {
    std::normal_distribution<double> normal;
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(normal(rng_), normal(rng_), normal(rng_));
    while (v.norm() < 1e-3);
    return v.normalized();
  }

  Eigen::Matrix3d rotation() {
    std::normal_distribution<double> normal;
    return Eigen::Quaterniond(normal(rng_), normal(rng_), normal(rng_), normal(rng_))
        .normalized()
        .toRotationMatrix();
  }

 private:
  static bool branches(const Model& m) {
    std::vector<int> children(m.joints.size() + 1, 0);
    for (const auto& j : m.joints) ++children[j.parent + 1];
    return std::any_of(children.begin(), children.end(), [](int c) { return c > 1; });
  }

  Model::Joint joint(int i, const RandomModelOptions& options, int coordinate) {
    Model::Joint j;
    j.name = "joint" + std::to_string(i);
    j.type = chance(0.25) ? JointType::kPrismatic : JointType::kRevolute;
    j.parent = options.chain ? i - 1 : (i == 0 || chance(0.1) ? -1 : int(uniform(0.0, i)));
    j.placement.rotation = enclose(chance(0.2) ? Eigen::Matrix3d::Identity() : rotation());
    j.placement.translation = enclose(Eigen::Vector3d(vector(3, 0.4)));
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    if (chance(0.5))
      axis[int(uniform(0.0, 3.0))] = chance(0.5) ? 1.0 : -1.0;
    else
      axis = unit_vector();
    j.axis = enclose(axis);
    j.coordinate = coordinate;
    return j;
  }

  // Principal moments obeying the triangle inequality, as a physical body's do.
  Inertia<Interval> body() {
    const double mass = uniform(0.2, 3.0);
    Eigen::Vector3d principal;
    do principal = Eigen::Vector3d(uniform(0.005, 0.1), uniform(0.005, 0.1), uniform(0.005, 0.1));
    while (2.0 * principal.maxCoeff() > principal.sum());
    const Eigen::Matrix3d frame = rotation();
    RoundingScope rounding;
    return inertia_from_com(enclose(mass), enclose(Eigen::Vector3d(vector(3, 0.2))),
                            enclose(Eigen::Matrix3d(frame * principal.asDiagonal() * frame.transpose())));
  }

  Interval enclose(double c) {
    if (radius_ == 0.0) return Interval(c);
    const double r = radius_ * std::fabs(c);
    return Interval(std::nextafter(c - r, -INFINITY), std::nextafter(c + r, INFINITY));
  }
  template <int R, int C>
  Eigen::Matrix<Interval, R, C> enclose(const Eigen::Matrix<double, R, C>& m) {
    Eigen::Matrix<Interval, R, C> r;
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < C; ++j) r(i, j) = enclose(m(i, j));
    return r;
  }

  std::mt19937_64 rng_;
  double radius_ = 0.0;
};

}  // namespace fbv::test
