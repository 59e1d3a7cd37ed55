// The constants of the paper's conditions (45)-(50), certified over the model's domain D.
// Each is an enclosure [lower, upper] of the exact constant: for a supremum, `lower` is a
// rigorous lower bound of the value at the witness point and `upper` a proven bound over the
// whole domain; for an infimum, `lower` is the proven bound and `upper` the witness value.
// Definitions: shared/notes/METHOD.md, "Constants". Where each is computed:
//   lambda_max_H, lambda_min_H                    src/constants/mass_matrix_constants.cpp
//   max_norm_g, k_g                               src/constants/gravity_constants.cpp
//   k_C                                           src/constants/coriolis_constant.cpp
//   k_K, k_B, {min,max}_lambda_{min,max}_{K,B}_s  src/constants/suspension_constants.cpp
//   k_x                                           src/constants/equilibrium_bound.cpp
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fbv/bnb/maximize.hpp"
#include "fbv/model/robot_model.hpp"

namespace fbv {

enum class Sense { kSupremum, kInfimum };

struct CertifiedConstant {
  std::string name;
  Sense sense = Sense::kSupremum;
  double lower = 0, upper = 0;
  std::vector<std::pair<std::string, double>> witness;  // coordinate -> value
  bnb::Status status = bnb::Status::kGapReached;
  std::size_t boxes = 0;
  double seconds = 0;
  std::vector<std::string> cover_coordinates;  // the cover's dimensions, in order
  bnb::Cover cover;
  std::string note;  // e.g. how the domain was restricted, or an analytic shortcut
  bool valid = true;  // false: the enclosure could not be proven (see note); never certify on it

  double relative_gap() const { return bnb::relative_gap(lower, upper); }
  // The side of the enclosure that makes the paper's conditions hardest.
  double conservative() const { return sense == Sense::kSupremum ? upper : lower; }
};

struct ConstantsOptions {
  double relative_gap = 1e-3;
  double time_limit_seconds = 0;  // per constant; 0: none
  std::size_t max_boxes = 2'000'000;
  int threads = 0;
  bool progress = false;
};

struct ConstantsReport {
  std::string model;
  std::vector<std::pair<std::string, Interval>> domain;
  std::vector<CertifiedConstant> constants;

  const CertifiedConstant& get(const std::string& name) const;
};

// All constants, in dependency order (k_x before the eigenvalue bounds on ||x_p|| <= k_x).
ConstantsReport compute_constants(const RobotModel& robot, const ConstantsOptions& options);

// The individual constants.
CertifiedConstant lambda_max_H(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant lambda_min_H(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant max_norm_g(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant k_g(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant k_C(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant k_K(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant k_B(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant k_x(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant max_lambda_max_K_s(const RobotModel& robot, const ConstantsOptions& options);
CertifiedConstant max_lambda_max_B_s(const RobotModel& robot, const ConstantsOptions& options);
// Over ||x_p|| <= k_x, given k_x's enclosure.
CertifiedConstant min_lambda_min_K_s(const RobotModel& robot, const Interval& k_x, const ConstantsOptions& options);
CertifiedConstant min_lambda_min_B_s(const RobotModel& robot, const Interval& k_x, const ConstantsOptions& options);

namespace detail {
// Shared by the constants' implementations.
bnb::Box full_domain(const RobotModel& robot);
bnb::Box passive_domain(const RobotModel& robot);
bnb::Options engine_options(const ConstantsOptions& options, const std::string& label);
CertifiedConstant from_result(const std::string& name, Sense sense, const bnb::Result& r,
                              const std::vector<std::string>& coordinates);
std::vector<std::string> coordinate_names(const RobotModel& robot, bool passive_only);
}  // namespace detail

}  // namespace fbv
