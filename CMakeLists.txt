cmake_minimum_required(VERSION 3.25)
project(fbverify VERSION 0.2.0 LANGUAGES CXX)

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

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/fbv/version.hpp @ONLY)

# The trusted core: interval type, rigorous elementary functions. Kept as its own library so
# that what must be audited is visible in the build.
file(GLOB FBV_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(fbv_core STATIC ${FBV_CORE_SOURCES})
target_include_directories(fbv_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fbv_core PUBLIC Eigen3::Eigen Boost::headers)

# Everything above the core: models, dynamics, constants, certification. One folder per layer.
file(GLOB FBV_SOURCES CONFIGURE_DEPENDS
  src/io/*.cpp src/model/*.cpp src/dynamics/*.cpp src/linalg/*.cpp src/bnb/*.cpp src/constants/*.cpp src/certify/*.cpp src/checker/*.cpp
  src/report/*.cpp src/region/*.cpp src/simulate/*.cpp)
add_library(fbv STATIC ${FBV_SOURCES} src/empty.cpp)
target_include_directories(fbv PUBLIC ${urdfdom_INCLUDE_DIRS})
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
target_link_libraries(fbv PUBLIC fbv_core TBB::tbb yaml-cpp ${urdfdom_LIBRARIES} ${TINYXML_LIBRARY}
  nlohmann_json::nlohmann_json fmt::fmt OpenSSL::Crypto ${FBV_MPFI_LIBRARIES} mujoco::mujoco)

file(GLOB FBV_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(fbverify ${FBV_CLI_SOURCES})
target_include_directories(fbverify PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(fbverify PRIVATE fbv CLI11::CLI11)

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
