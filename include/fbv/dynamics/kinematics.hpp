// Forward kinematics: body placements relative to their parents (the first pass of every
// dynamics algorithm) and in the world frame.
#pragma once

#include <vector>

#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/spatial.hpp"

namespace fbv {

// Fills data.liMi. The algorithms work in body frames with these parent-relative placements
// only: a quantity of a subtree then depends on exactly the joints it physically depends on
// (H_ij on the joints between i and j, not on the root's), which keeps interval enclosures
// free of the width of unrelated coordinates.
template <class M, class S>
const std::vector<Placement<S>>& compute_joint_placements(const ModelTpl<M>& model,
                                                          DataTpl<S>& data, const VectorX<S>& q) {
  for (std::size_t i = 0; i < model.joints.size(); ++i)
    data.liMi[i] = joint_placement(model.joints[i], q[model.joints[i].coordinate]);
  return data.liMi;
}

// Fills data.liMi and data.oMi.
template <class M, class S>
const std::vector<Placement<S>>& forward_kinematics(const ModelTpl<M>& model, DataTpl<S>& data,
                                                    const VectorX<S>& q) {
  compute_joint_placements(model, data, q);
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const int parent = model.joints[i].parent;
    data.oMi[i] = parent < 0 ? data.liMi[i] : data.oMi[parent] * data.liMi[i];
  }
  return data.oMi;
}

}  // namespace fbv
