# FBV_SANITIZE: AddressSanitizer and UndefinedBehaviorSanitizer on every target (GCC or clang);
# any undefined behaviour aborts the test that meets it.
# FBV_FUZZ: the same with clang, and libFuzzer's coverage instrumentation for tests/fuzz (the CI
# job of scripts/sanitize.sh: one build runs the input-facing tests and the fuzzers).
# Neither changes the floating-point flags: the sanitizers leave the rounding mode alone, and
# the interval code checks it on every operation.
if(FBV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FBV_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(FBV_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(FBV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
