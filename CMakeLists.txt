cmake_minimum_required(VERSION 3.25)
project(fbverify VERSION 0.2.0 LANGUAGES CXX
  DESCRIPTION "certified PID gains for manipulators on flexible, suspended bases")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FloatingPointFlags)
fbv_refuse_unsafe_math()
# Project-wide: tests and benchmarks are built with exactly the release binary's FP flags.
add_compile_options(${FBV_FP_FLAGS} -Wall -Wextra)
# Aggregates are brace-initialised by their leading members on purpose ({file}, Style{stroke,
# width}): the rest have default member initialisers, which GCC's warning ignores (Clang's does).
add_compile_options(-Wno-missing-field-initializers)
# GCC 12 reports -Wrestrict on std::string's operator+ at -O3, a false positive (GCC PR 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

option(FBV_BUILD_TESTS "Build the test suite" ON)
option(FBV_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(FBV_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FBV_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; implies FBV_SANITIZE)" OFF)
include(Sanitizers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(urdfdom REQUIRED)
find_package(OpenSSL REQUIRED)
# MPFI (on MPFR and GMP): `fbverify check --exact` (src/checker) and the core's test oracles.
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
set(FBV_MPFI_LIBRARIES ${MPFI_LIBRARY} ${MPFR_LIBRARY} ${GMP_LIBRARY})
find_package(mujoco REQUIRED)
# Ceres' Levenberg-Marquardt: the model-predictive planner of `simulate --planner mpc` (src/simulate/mpc_planner.cpp).
find_package(Ceres REQUIRED)
# Debian 12's libmujoco-dev exports /usr/include/libqhull_r/, which only libqhull-dev (not a
# dependency; no public MuJoCo header needs it) provides: keep the include dirs that exist.
get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(mujoco_existing_includes)
foreach(dir IN LISTS mujoco_includes)
  if(EXISTS "${dir}")
    list(APPEND mujoco_existing_includes "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${mujoco_existing_includes}")

# The commit `fbverify --version` names, read when CMake configures (so a commit made since shows
# after the next configure); "unknown" outside a git checkout of this tree, e.g. from a tarball.
set(FBV_COMMIT unknown)
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} RESULT_VARIABLE git_status
    OUTPUT_VARIABLE git_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(git_status EQUAL 0)
    set(FBV_COMMIT ${git_commit})
  endif()
endif()
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/fbv/version.hpp @ONLY)

# The trusted core: interval type, rigorous elementary functions. Kept as its own library so
# that what must be audited is visible in the build.
include(Layers)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
# Lowest first; each layer names the layers it uses (the ones below those come with them).
# core, io and checker are the trusted part with the certificate's format (docs/architecture.md).
fbv_layer(core LINK Eigen3::Eigen Boost::headers)
target_include_directories(fbv_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The build sets the FP flags project-wide; a consumer of the installed package compiles the core's
# inline interval code itself, so it gets them from the target.
target_compile_options(fbv_core INTERFACE "$<INSTALL_INTERFACE:${FBV_FP_FLAGS}>")
fbv_layer(io DEPENDS core LINK fmt::fmt nlohmann_json::nlohmann_json)
fbv_layer(linalg DEPENDS core)
fbv_layer(model DEPENDS io linalg LINK yaml-cpp ${urdfdom_LIBRARIES} ${TINYXML_LIBRARY} fmt::fmt)
target_include_directories(fbv_model PUBLIC ${urdfdom_INCLUDE_DIRS})
fbv_layer(dynamics DEPENDS model)
fbv_layer(gains DEPENDS model LINK yaml-cpp fmt::fmt)
fbv_layer(bnb DEPENDS core)
fbv_layer(search DEPENDS bnb LINK TBB::tbb)
fbv_layer(problems DEPENDS dynamics bnb LINK nlohmann_json::nlohmann_json fmt::fmt)
fbv_layer(constants DEPENDS problems search LINK fmt::fmt)
fbv_layer(conditions DEPENDS problems gains LINK nlohmann_json::nlohmann_json fmt::fmt OpenSSL::Crypto)
fbv_layer(certify DEPENDS conditions constants)
fbv_layer(shard DEPENDS certify LINK fmt::fmt nlohmann_json::nlohmann_json)
fbv_layer(checker DEPENDS conditions LINK ${FBV_MPFI_LIBRARIES})
fbv_layer(region DEPENDS certify)
fbv_layer(report DEPENDS region)
# Not exported: a consumer would have to repeat the repair of mujoco::mujoco's include dirs above.
fbv_layer(simulate NOT_EXPORTED DEPENDS region report LINK mujoco::mujoco TBB::tbb Ceres::ceres)
fbv_layer(govern NOT_EXPORTED DEPENDS simulate LINK TBB::tbb)
fbv_layer(cli PROGRAM fbverify DEPENDS checker govern shard LINK CLI11::CLI11)
target_include_directories(fbverify PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
fbv_write_layer_table(${CMAKE_CURRENT_BINARY_DIR}/layers.txt)
fbv_write_link_closure(fbv_checker ${CMAKE_CURRENT_BINARY_DIR}/checker-links.txt)
include(Install)
# Everything but the command line, for the tests, fuzzers and benchmarks.
add_library(fbv INTERFACE)
target_link_libraries(fbv INTERFACE fbv_checker fbv_govern fbv_shard)

if(FBV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FBV_BUILD_TESTS OR FBV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(FBV_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
