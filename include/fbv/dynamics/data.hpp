// Scratch space and outputs of the dynamics algorithms (Pinocchio-style Data), for one scalar S:
// the model stays constant and shareable, each evaluation writes only into its Data. Per-body
// entries are indexed like model.joints; matrices and vectors like q (joint.coordinate).
#pragma once

#include <vector>

#include "fbv/dynamics/spatial.hpp"
#include "fbv/model/rigid_body_model.hpp"

namespace fbv {

template <class S>
struct DataTpl {
  template <class M>
  explicit DataTpl(const ModelTpl<M>& model)
      : liMi(model.joints.size()),
        oMi(model.joints.size()),
        v(model.joints.size()),
        a(model.joints.size()),
        f(model.joints.size()),
        Ycrb(model.joints.size()),
        gravity_in_body(model.joints.size()),
        subtree_mass(model.joints.size()),
        subtree_first_moment(model.joints.size()),
        H(MatrixX<S>::Zero(model.nq(), model.nq())),
        tau(VectorX<S>::Zero(model.nq())),
        g(VectorX<S>::Zero(model.nq())),
        Cqd(VectorX<S>::Zero(model.nq())) {}

  std::vector<Placement<S>> liMi;       // body i in its parent body's frame (world's for a root)
  std::vector<Placement<S>> oMi;        // body i in the world frame
  std::vector<Motion<S>> v;             // spatial velocity of body i, in its frame
  std::vector<Motion<S>> a;             // spatial acceleration of body i, in its frame
  std::vector<Force<S>> f;              // force joint i transmits to its subtree, in frame i
  std::vector<SpatialInertia<S>> Ycrb;  // composite inertia of the subtree of body i, frame i
  std::vector<Vector3<S>> gravity_in_body;       // gravity acceleration in frame i
  std::vector<S> subtree_mass;                   // mass of the subtree of body i
  std::vector<Vector3<S>> subtree_first_moment;  // its first moment about origin i, frame i

  MatrixX<S> H;    // mass matrix (mass_matrix)
  VectorX<S> tau;  // inverse dynamics (rnea)
  VectorX<S> g;    // generalized gravity, ∂P_g/∂q (gravity_vector)
  VectorX<S> Cqd;  // C(q, qd) qd (coriolis_times_velocity)
};

using Data = DataTpl<Interval>;

}  // namespace fbv
