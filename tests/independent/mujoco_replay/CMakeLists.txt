# The independent MuJoCo replay (README.md here): built only when libmujoco is found
# (Debian libmujoco-dev, scripts/setup.sh). It links no graspgen library and includes no
# graspgen header: a check of the planner's lists must not share the planner's code.
find_package(mujoco QUIET)
if(NOT mujoco_FOUND)
  message(STATUS "mujoco_replay: libmujoco not found (apt-get install libmujoco-dev), not built")
  return()
endif()
add_executable(mujoco_replay main.cpp grasp_list.cpp hand_mjcf.cpp mesh_io.cpp object_shell.cpp replay.cpp)
target_link_libraries(mujoco_replay PRIVATE mujoco::mujoco yaml-cpp urdfdom::urdfdom_model assimp::assimp
                      Eigen3::Eigen CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(mujoco_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_test(NAME independent_mujoco_replay COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.sh
         ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR})
set_tests_properties(independent_mujoco_replay PROPERTIES LABELS cli TIMEOUT 300)
