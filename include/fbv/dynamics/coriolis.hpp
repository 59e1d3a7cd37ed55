// Coriolis and centrifugal generalized forces C(q, qd) qd.
#pragma once

#include "fbv/dynamics/data.hpp"
#include "fbv/dynamics/rnea.hpp"

namespace fbv {

// Fills and returns data.Cqd = C(q, qd) qd = rnea(q, qd, 0) − g(q), computed by an RNEA without
// gravity instead of the subtraction, which would add the width of g to an interval result.
template <class M, class S>
const VectorX<S>& coriolis_times_velocity(const ModelTpl<M>& model, DataTpl<S>& data,
                                          const VectorX<S>& q, const VectorX<S>& qd) {
  detail::rnea_passes(model, data, q, qd, nullptr, false, data.Cqd);
  return data.Cqd;
}

}  // namespace fbv
