# Fuzzing harnesses: libFuzzer entry points that call the library (never the CLI), one line each
# below: harness NAME is NAME_fuzz.cpp, followed by the globs (in the source tree) of its seeds.
# The seeds are copied into <build>/fuzz-seeds/NAME beside the committed seeds/NAME (small
# hand-made inputs and the fuzzer's findings kept as regressions). Each harness has a replay
# binary and a test, fuzz_replay_NAME, that runs every seed through it; with FBV_FUZZ (clang)
# also a libFuzzer binary fuzz_NAME (scripts/fuzz.sh runs them).
set(FBV_FUZZ_SEED_DIR ${PROJECT_BINARY_DIR}/fuzz-seeds)
if(FBV_FUZZ)
  add_custom_target(fuzzers)
endif()

function(fbv_fuzz_harness name)
  set(seeds)
  foreach(pattern IN LISTS ARGN)
    file(GLOB found CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/${pattern})
    list(APPEND seeds ${found})
  endforeach()
  foreach(seed IN LISTS seeds)
    string(REPLACE "/" "-" flat ${seed})  # models/planar/model.yaml -> models-planar-model.yaml
    configure_file(${PROJECT_SOURCE_DIR}/${seed} ${FBV_FUZZ_SEED_DIR}/${name}/${flat} COPYONLY)
  endforeach()
  # The replay binary and its test always; with FBV_FUZZ also the libFuzzer binary, so that one
  # sanitizer build (scripts/sanitize.sh) replays the corpora and fuzzes.
  add_executable(fuzz_${name}_replay ${name}_fuzz.cpp replay_main.cpp)
  add_test(NAME fuzz_replay_${name}
           COMMAND fuzz_${name}_replay ${FBV_FUZZ_SEED_DIR}/${name} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES ENVIRONMENT "FBV_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  set(targets fuzz_${name}_replay)
  if(FBV_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzzers fuzz_${name})
    list(APPEND targets fuzz_${name})
  endif()
  foreach(target IN LISTS targets)
    target_link_libraries(${target} PRIVATE fbv)
    target_compile_definitions(${target} PRIVATE FBV_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endfunction()

fbv_fuzz_harness(model models/*/model*.yaml)
fbv_fuzz_harness(urdf models/*/*.urdf)
fbv_fuzz_harness(gains models/*/gains*.yaml tests/gains/data/*.yaml)
# Not the 6-joint Jaco's certificate: 1.6 MB that a replay takes minutes over (tens under ASan);
# the four others cover the same format.
fbv_fuzz_harness(certificate proofs/rover-*.cert.json proofs/planar-*.cert.json proofs/jaco-on-rover-3-joints-*.cert.json)
