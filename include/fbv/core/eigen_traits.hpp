// Eigen's NumTraits for fbverify's scalars (Interval, Affine, Dual): each is a real, signed type
// that needs initialising, built on a scalar `Of` (double, or a dual's value type) whose limits
// it takes. Only the costs differ; Eigen uses them to decide how far to unroll.
#pragma once

#include <Eigen/Core>

namespace fbv {

template <class Scalar, class Of, int Read, int Add, int Mul>
struct RealNumTraits : Eigen::GenericNumTraits<Scalar> {
  using Real = Scalar;
  using NonInteger = Scalar;
  using Nested = Scalar;
  using Literal = Scalar;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = Read,
    AddCost = Add,
    MulCost = Mul
  };
  static Real epsilon() { return Real(Eigen::NumTraits<Of>::epsilon()); }
  static Real dummy_precision() { return Real(Eigen::NumTraits<Of>::dummy_precision()); }
  static Real highest() { return Real(Eigen::NumTraits<Of>::highest()); }
  static Real lowest() { return Real(Eigen::NumTraits<Of>::lowest()); }
  static int digits10() { return Eigen::NumTraits<Of>::digits10(); }
};

}  // namespace fbv
