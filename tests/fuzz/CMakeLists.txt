# Fuzz harnesses. Every build makes fuzz_replay_<name> (the harness with fuzz_replay.cpp's main)
# and a test that runs the seed corpus and the crash regressions through it; a clang build with
# GRASPGEN_FUZZ=ON (scripts/fuzz.sh) also makes fuzz_<name>, the libFuzzer binary. The readers
# (job ... scene), then merge, verify and the writers' round trip; the harnesses that need a hand,
# an object or a job take them from the source tree (GRASPGEN_FUZZ_SOURCE_DIR).
set(FUZZ_HARNESSES job:graspgen_job grasp_list:graspgen_io mesh:graspgen_mesh hand:graspgen_hand part:graspgen_job
    select_job:graspgen_select robot:graspgen_select scene:graspgen_select merge:graspgen_job verify:graspgen_grasp
    writers:graspgen_job)
foreach(entry ${FUZZ_HARNESSES})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  if(GRASPGEN_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${lib})
    target_compile_definitions(fuzz_${name} PRIVATE GRASPGEN_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_replay_${name} fuzz_${name}.cpp fuzz_replay.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE ${lib})
    target_compile_definitions(fuzz_replay_${name} PRIVATE GRASPGEN_FUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_dependencies(graspgen_tests fuzz_replay_${name})
    add_test(NAME fuzz_replay_${name}
             COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
