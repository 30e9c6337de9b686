# Every tests/<stage>/test_*.cpp is its own GoogleTest executable, registered with CTest.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
# every test executable, without the apps and benchmarks (the sanitizer build of scripts/test.sh)
add_custom_target(graspgen_tests)
foreach(src ${TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(stage ${dir} NAME)
  set(target ${stage}_${name})
  add_executable(${target} ${src})
  add_dependencies(graspgen_tests ${target})
  # a test of stage X links only graspgen_X (and what it needs), so stages build independently
  if(TARGET graspgen_${stage})
    target_link_libraries(${target} PRIVATE graspgen_${stage} GTest::gtest_main)
  else()
    target_link_libraries(${target} PRIVATE graspgen_lib GTest::gtest_main)
  endif()
  target_compile_definitions(${target} PRIVATE
    GRASPGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRASPGEN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS ${stage})
endforeach()
# the planner's tests read their jobs with the job file reader (a layer above the planner)
target_link_libraries(grasp_test_planner PRIVATE graspgen_job)
# no include runs up the layers (lib/graspgen/<layer>/, the order in the script)
add_test(NAME check_layers COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_layers.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(check_layers PROPERTIES LABELS cli)
# Whole-run tests (command line, goldens) live in tests/cli/*.sh and are registered there.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES LABELS cli)
endforeach()
# A real one-node Slurm cluster (needs root, slurm-wlm and munge): label slurm, run
# alone (RUN_SERIAL) so its daemons and array tasks do not compete with other tests
add_test(NAME slurm_array COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_array.sh ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_array PROPERTIES LABELS "cli;slurm" RUN_SERIAL TRUE TIMEOUT 400)
# The independent MuJoCo replay of lists (no graspgen code; built when libmujoco is found)
add_subdirectory(independent/mujoco_replay)
# Fuzz harnesses: replayed on their corpus and regressions here; fuzzed by scripts/fuzz.sh.
add_subdirectory(fuzz)
# The installed CMake package, used by a project of its own (tests/consumer)
add_test(NAME package_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
  $<TARGET_EXISTS:graspgen_python>)
set_tests_properties(package_consumer PROPERTIES LABELS "cli;package" TIMEOUT 600)
# The Python module's tests (pytest; tests/python), when the module is built
if(TARGET graspgen_python)
  add_test(NAME python_tests COMMAND ${GRASPGEN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_tests PROPERTIES LABELS "cli;python" TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRASPGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR};GRASPGEN_BIN_DIR=${PROJECT_BINARY_DIR}/bin")
endif()
