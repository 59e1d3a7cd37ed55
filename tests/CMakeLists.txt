find_package(GTest REQUIRED)
include(GoogleTest)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

# One executable per source folder, mirroring src/.
function(fbv_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "FBV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

fbv_add_test_suite(core_tests
  SOURCES core/interval_basic_test.cpp
  LIBS fbv_core TBB::tbb ${MPFI_LIBRARY} ${MPFR_LIBRARY} ${GMP_LIBRARY})
