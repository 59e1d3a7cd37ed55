// Rounding-mode discipline for every interval computation in fbverify (trusted core).
//
// fbv::Interval uses Boost's "opposite" trick: both bounds are computed in ONE rounding mode
// (upward), the lower bound as -((-a) op b). That mode must be in force whenever interval
// arithmetic runs, and it is per thread. RoundingScope establishes it (RAII, nestable); every
// interval operation verifies it through MXCSR and throws RoundingError if it is not in force,
// so a forgotten scope (e.g. on a TBB worker) is a loud failure, never a silently wrong bound.
#pragma once

#include <cfenv>
#include <cstdint>
#include <stdexcept>

#if defined(__FAST_MATH__)
#error "fbverify must not be compiled with -ffast-math/-Ofast: it breaks interval bounds"
#endif
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "fbverify must not be compiled with -ffinite-math-only"
#endif
#if !defined(__x86_64__) || !defined(__SSE2_MATH__)
#error "fbverify's rounding checks assume x86-64 with SSE2 floating point (no x87 math)"
#endif

#include <xmmintrin.h>

namespace fbv {

class RoundingError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

namespace mxcsr {
inline constexpr std::uint32_t kRoundingBits = 0x6000;  // RC field
inline constexpr std::uint32_t kRoundUp = 0x4000;
inline constexpr std::uint32_t kFlushToZero = 0x8000;       // FTZ
inline constexpr std::uint32_t kDenormalsAreZero = 0x0040;  // DAZ
inline std::uint32_t read() { return _mm_getcsr(); }
}  // namespace mxcsr

[[noreturn]] void throw_rounding_error(std::uint32_t csr);

// True when SSE rounds upward and neither FTZ nor DAZ is set: the state interval code needs.
inline bool upward_rounding_in_force() {
  const std::uint32_t csr = mxcsr::read();
  return (csr & (mxcsr::kRoundingBits | mxcsr::kFlushToZero | mxcsr::kDenormalsAreZero)) ==
         mxcsr::kRoundUp;
}

inline void require_upward_rounding() {
  if (!upward_rounding_in_force()) [[unlikely]]
    throw_rounding_error(mxcsr::read());
}

// Sets round-upward for the lifetime of the object and restores the previous mode after.
// Construct one at the top of every function (or task) that does interval work.
class RoundingScope {
 public:
  RoundingScope() : saved_(std::fegetround()) { std::fesetround(FE_UPWARD); }
  ~RoundingScope() { std::fesetround(saved_); }
  RoundingScope(const RoundingScope&) = delete;
  RoundingScope& operator=(const RoundingScope&) = delete;

 private:
  int saved_;
};

// Temporarily selects another mode (e.g. round-to-nearest around a libm call) and restores
// the previous one.
class TemporaryRounding {
 public:
  explicit TemporaryRounding(int mode) : saved_(std::fegetround()) { std::fesetround(mode); }
  ~TemporaryRounding() { std::fesetround(saved_); }
  TemporaryRounding(const TemporaryRounding&) = delete;
  TemporaryRounding& operator=(const TemporaryRounding&) = delete;

 private:
  int saved_;
};

// Keeps GCC from moving a floating-point computation across a rounding-mode change
// (GCC bug 34678: fesetround is not treated as a dependency of FP operations).
inline void fp_barrier(double& x) { asm volatile("" : "+x"(x)); }

}  // namespace fbv
