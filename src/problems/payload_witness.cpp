// Witnesses of rigid-body constants under a payload range. The interval model encloses every
// payload, so bounds cover them all; a witness must instead be attained by one admissible
// payload, so it is evaluated on the models at each candidate payload and the best one is kept.
#include <memory>

#include "fbv/problems/constant_problem.hpp"

namespace fbv {
namespace {

class AdmissiblePayloadWitness : public bnb::Objective {
 public:
  AdmissiblePayloadWitness(std::unique_ptr<bnb::Objective> over_all, const RobotModel& robot, ConstantId id)
      : over_all_(std::move(over_all)),
        candidates_(payload_candidates(*robot.payload)),
        supremum_(info_of(id).sense == Sense::kSupremum) {
    for (const PayloadPoint& c : candidates_) {
      robots_.push_back(std::make_unique<RobotModel>(at_payload(robot, c)));
      at_candidate_.push_back(constant_problem(*robots_.back(), id).objective);
    }
  }

  int dimension() const override { return over_all_->dimension(); }
  bnb::Evaluation evaluate(const bnb::Box& box) const override { return over_all_->evaluate(box); }
  double estimate(std::span<const double> x) const override { return over_all_->estimate(x); }

  // A supremum's witness gives its lower side, an infimum's its upper side.
  bnb::Witness witness(std::span<const double> probe) const override {
    bnb::Witness best{{probe.begin(), probe.end()}, Interval::entire(), false};
    for (std::size_t j = 0; j < at_candidate_.size(); ++j) {
      bnb::Witness w = at_candidate_[j]->witness(probe);
      if (!w.valid) continue;
      const bool better = !best.valid || (supremum_ ? w.value.lower() > best.value.lower() : w.value.upper() < best.value.upper());
      if (!better) continue;
      best = std::move(w);
      best.parameters = witness_entries(candidates_, static_cast<int>(j));
    }
    return best;
  }

 private:
  std::unique_ptr<bnb::Objective> over_all_;
  std::vector<PayloadPoint> candidates_;
  bool supremum_;
  std::vector<std::unique_ptr<RobotModel>> robots_;  // the objectives below refer to them
  std::vector<std::unique_ptr<bnb::Objective>> at_candidate_;
};

}  // namespace

void detail::witness_at_admissible_payloads(ConstantProblem& problem, const RobotModel& robot) {
  problem.objective = std::make_unique<AdmissiblePayloadWitness>(std::move(problem.objective), robot, problem.id);
}

}  // namespace fbv
