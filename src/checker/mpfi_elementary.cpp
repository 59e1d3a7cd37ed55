// Each function converts [x] exactly to an MPFI interval of kWorkingPrecision bits, lets MPFI
// enclose the range, and rounds MPFI's endpoints outward to doubles. Directed rounding of an
// outward-rounded endpoint gives the optimal double bound whenever MPFI's endpoint is the
// correctly rounded one, so these results are at least as tight as the default backend's.
// Where MPFI's conventions differ from the core's (sin and cos of an infinite point, log of
// non-positive numbers), the core's are kept; tests/checker/mpfi_elementary_test.cpp compares
// both backends on the edge cases.
#include "fbv/checker/mpfi_elementary.hpp"

#include <mpfi.h>
#include <mpfr.h>

#include <cfenv>
#include <cmath>

namespace fbv {
namespace {

// Far above the 53 bits of the operands, so that MPFI's quadrant and pole analysis is sharp.
constexpr mpfr_prec_t kWorkingPrecision = 128;

class MpfiInterval {
 public:
  MpfiInterval() { mpfi_init2(v_, kWorkingPrecision); }
  ~MpfiInterval() { mpfi_clear(v_); }
  MpfiInterval(const MpfiInterval&) = delete;
  MpfiInterval& operator=(const MpfiInterval&) = delete;
  operator mpfi_ptr() { return v_; }
  mpfr_srcptr left() const { return &v_->left; }
  mpfr_srcptr right() const { return &v_->right; }

 private:
  mpfi_t v_;
};

using MpfiFunction = int (*)(mpfi_ptr, mpfi_srcptr);

// MPFI's enclosure of f over [lo, hi], rounded outward to doubles. MPFR and MPFI run in
// round-to-nearest, the mode they are built and tested in; the caller's mode is restored.
Interval enclose(MpfiFunction f, double lo, double hi) {
  TemporaryRounding nearest(FE_TONEAREST);
  fp_barrier(lo);
  fp_barrier(hi);
  MpfiInterval x, y;
  mpfi_interv_d(x, lo, hi);
  f(y, x);
  double r_lo = mpfr_get_d(y.left(), MPFR_RNDD);
  double r_hi = mpfr_get_d(y.right(), MPFR_RNDU);
  fp_barrier(r_lo);
  fp_barrier(r_hi);
  return Interval::raw(r_lo, r_hi);  // a NaN endpoint (none expected) gives the whole line
}

Interval enclose(MpfiFunction f, const Interval& x) { return enclose(f, x.lower(), x.upper()); }

// MPFI gives the whole line for sin and cos of [inf, inf] or [-inf, -inf]; as the default
// backend, bound them by [-1, 1].
Interval sinusoid(MpfiFunction f, const Interval& x) {
  const Interval r = enclose(f, x);
  return Interval::raw(std::fmax(r.lower(), -1.0), std::fmin(r.upper(), 1.0));
}

Interval mpfi_sin_range(const Interval& x) { return sinusoid(mpfi_sin, x); }
Interval mpfi_cos_range(const Interval& x) { return sinusoid(mpfi_cos, x); }
SinCos mpfi_sincos_range(const Interval& x) { return {sinusoid(mpfi_sin, x), sinusoid(mpfi_cos, x)}; }
Interval mpfi_tan_range(const Interval& x) { return enclose(mpfi_tan, x); }
Interval mpfi_exp_range(const Interval& x) { return enclose(mpfi_exp, x); }

// MPFI has no value for log on negative numbers; as the default backend, enclose the range
// over [x] ∩ (0, inf), and give the whole line where that is empty.
Interval mpfi_log_range(const Interval& x) {
  if (x.upper() <= 0.0) return Interval::entire();
  return enclose(mpfi_log, std::fmax(x.lower(), 0.0), x.upper());
}

constexpr ElementaryBackend kMpfiBackend{"MPFI " MPFI_VERSION_STRING " (proven)", true,
                                         mpfi_sin_range, mpfi_cos_range, mpfi_sincos_range,
                                         mpfi_tan_range, mpfi_exp_range, mpfi_log_range};

}  // namespace

const ElementaryBackend& mpfi_backend() { return kMpfiBackend; }

}  // namespace fbv
