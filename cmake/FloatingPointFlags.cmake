# Floating-point flags every translation unit needs for sound interval bounds (notes/RIGOR.md):
#   -frounding-math      GCC must not assume round-to-nearest (no constant folding of inexact
#                        operations, no sign-symmetric rewrites that the opposite trick forbids);
#   -fno-builtin-sqrt    sqrt must be evaluated in the rounding mode in force at the call;
#   -ffp-contract=off    no fused multiply-add: the opposite trick assumes one rounding per op.
# Fast-math style flags are refused at configure time (and by #error in fbv/core/rounding.hpp):
# -Ofast links startup code that sets flush-to-zero for the whole process.
set(FBV_FP_FLAGS -frounding-math -fno-builtin-sqrt -ffp-contract=off -fno-fast-math)

function(fbv_refuse_unsafe_math)
  set(all_flags "${CMAKE_CXX_FLAGS} ${CMAKE_C_FLAGS}")
  foreach(config DEBUG RELEASE RELWITHDEBINFO MINSIZEREL)
    string(APPEND all_flags " ${CMAKE_CXX_FLAGS_${config}} ${CMAKE_C_FLAGS_${config}}")
  endforeach()
  foreach(bad -ffast-math -Ofast -funsafe-math-optimizations -ffinite-math-only
              -fassociative-math -freciprocal-math -mfpmath=387 -ffp-contract=fast)
    string(FIND "${all_flags}" "${bad}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "fbverify: ${bad} breaks interval bounds; remove it from the compiler flags")
    endif()
  endforeach()
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(WARNING "fbverify's rounding facts were measured with GCC; other compilers are untested")
  endif()
endfunction()
