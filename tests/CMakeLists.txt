find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per source folder, mirroring src/.
function(fbv_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "FBV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

set(ORACLE_LIBS ${FBV_MPFI_LIBRARIES})
find_package(orocos_kdl QUIET)
file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS core/*.cpp)
fbv_add_test_suite(core_tests SOURCES ${CORE_TEST_SOURCES} LIBS fbv_core TBB::tbb ${ORACLE_LIBS})
foreach(layer io model dynamics linalg gains bnb search problems constants conditions certify shard checker report region simulate govern cli)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${layer}/*.cpp)
  if(layer_sources)
    fbv_add_test_suite(${layer}_tests SOURCES ${layer_sources} LIBS fbv ${ORACLE_LIBS})
  endif()
endforeach()

# The layer check (cmake/check_layers.cmake) on the sources, and on a tree made to break it: a
# lower layer that includes a higher one's header must fail it.
add_test(NAME Layers.IncludesFollowTheLayers COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -DTABLE=${PROJECT_BINARY_DIR}/layers.txt -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set(upside_down ${CMAKE_CURRENT_BINARY_DIR}/layer-check-upside-down)
file(WRITE ${upside_down}/src/low/low.cpp "#include \"fbv/high/high.hpp\"\n")
file(WRITE ${upside_down}/include/fbv/high/high.hpp "#include \"fbv/low/low.hpp\"\n")
file(WRITE ${upside_down}/layers.txt "low=low\nhigh=high,low\n")
add_test(NAME Layers.AnIncludeOfAHigherLayerFails COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${upside_down}
         -DTABLE=${upside_down}/layers.txt -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(Layers.AnIncludeOfAHigherLayerFails PROPERTIES
  PASS_REGULAR_EXPRESSION "src/low/low.cpp: #include \"fbv/high/high.hpp\": layer low")

# The checker links neither the simulator nor the layers above it (cmake/check_link_closure.cmake),
# and a closure that holds MuJoCo must fail the check.
set(checker_forbidden "mujoco;fbv_simulate;fbv_region;fbv_report;fbv_cli;fbv_search;fbv_constants;fbv_certify;TBB")
add_test(NAME Layers.CheckerLinksNoSimulator COMMAND ${CMAKE_COMMAND} -DCLOSURE=${PROJECT_BINARY_DIR}/checker-links.txt
         "-DFORBIDDEN=${checker_forbidden}" -P ${PROJECT_SOURCE_DIR}/cmake/check_link_closure.cmake)
set(with_mujoco ${CMAKE_CURRENT_BINARY_DIR}/link-check-with-mujoco.txt)
file(WRITE ${with_mujoco} "fbv_checker\nfbv_certify\nmujoco::mujoco\n")
add_test(NAME Layers.ACheckerThatLinksMuJoCoFails COMMAND ${CMAKE_COMMAND} -DCLOSURE=${with_mujoco}
         "-DFORBIDDEN=${checker_forbidden}" -P ${PROJECT_SOURCE_DIR}/cmake/check_link_closure.cmake)
set_tests_properties(Layers.ACheckerThatLinksMuJoCoFails PROPERTIES PASS_REGULAR_EXPRESSION "mujoco::mujoco \\(matches mujoco\\)")

# docs/architecture.md, the newcomers' map, names only paths that exist.
add_test(NAME Docs.ArchitectureNamesPathsThatExist COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -DDOC=docs/architecture.md -P ${PROJECT_SOURCE_DIR}/cmake/check_doc_paths.cmake)

# The dynamics tests compare against Orocos KDL.
if(TARGET dynamics_tests)
  find_package(orocos_kdl REQUIRED)
  target_include_directories(dynamics_tests PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(dynamics_tests PRIVATE ${orocos_kdl_LIBRARIES})
endif()

# The tests of the MPFI backend (src/checker) reuse the core's elementary oracle.
if(TARGET checker_tests)
  target_sources(checker_tests PRIVATE core/elementary_oracle.cpp)
  target_link_libraries(checker_tests PRIVATE TBB::tbb)
endif()

# The CLI tests run the built fbverify binary, the corpus test on the fuzz seeds of tests/fuzz.
if(TARGET cli_tests)
  add_dependencies(cli_tests fbverify)
  target_compile_definitions(cli_tests PRIVATE FBV_BINARY="$<TARGET_FILE:fbverify>"
    FBV_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FBV_FUZZ_SEED_DIR="${PROJECT_BINARY_DIR}/fuzz-seeds")
endif()

# The constants' soundness tests run `fbverify eval` at a witness.
if(TARGET constants_tests)
  add_dependencies(constants_tests fbverify)
  target_compile_definitions(constants_tests PRIVATE FBV_BINARY="$<TARGET_FILE:fbverify>")
endif()

# The region tests run `fbverify region` end to end.
if(TARGET region_tests)
  add_dependencies(region_tests fbverify)
  target_compile_definitions(region_tests PRIVATE FBV_BINARY="$<TARGET_FILE:fbverify>")
endif()

# The installed tree is usable: a project outside the tree finds the package and links the core,
# and the installed binary certifies a shipped model from share/fbverify/ (docs/install.md): the
# planar tuned gains, the fastest shipped file that certifies (about 3 s at proofs.sh's budget).
add_test(NAME Install.ConsumerFindsThePackage COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
         -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check
         -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DGAINS=planar/gains-paper-tuned.yaml -DBOXES=5000
         -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)

# `fbverify --version` names the version and the commit CMake configured from.
add_test(NAME Version.NamesTheCommit COMMAND fbverify --version)
string(REPLACE "." "\\." version_pattern "fbverify ${PROJECT_VERSION} (commit ${FBV_COMMIT})")
string(REPLACE "(" "\\(" version_pattern "${version_pattern}")
string(REPLACE ")" "\\)" version_pattern "${version_pattern}")
set_tests_properties(Version.NamesTheCommit PROPERTIES PASS_REGULAR_EXPRESSION "^${version_pattern}\n$")

# The CI gate of action.yml and ci/fbverify.gitlab-ci.yml (scripts/ci-gate.sh), on the planar model.
add_test(NAME CiGate.RunsEveryFileAndFailsOnTheFirstNonPass
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/ci_gate_test.sh $<TARGET_FILE:fbverify> ${PROJECT_SOURCE_DIR})

# The GNU parallel recipe of docs/scale-out.md (ci/scale-out/gnu-parallel.sh): 8 shards, merged,
# the same verdict as the single run, and the merged certificate replays.
add_test(NAME ScaleOut.GnuParallelRecipeMatchesTheSingleRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/scale_out_test.sh $<TARGET_FILE:fbverify> ${PROJECT_SOURCE_DIR})
