# A static library per pipeline stage (folder under graspgen/); graspgen_lib bundles them all.
# New .cpp files are picked up by the globs.
# GLPK has no CMake package: an imported target, re-made by graspgenConfig.cmake for installed use
add_library(graspgen::glpk UNKNOWN IMPORTED GLOBAL)
set_target_properties(graspgen::glpk PROPERTIES IMPORTED_LOCATION ${GLPK_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${GLPK_INCLUDE_DIR})
function(graspgen_stage name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/graspgen/${name}/*.cpp)
  add_library(graspgen_${name} STATIC ${srcs})
  # PIC: the stages also link into the Python module (app/python/); installed as graspgen::NAME
  set_target_properties(graspgen_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  target_include_directories(graspgen_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:include>)
  target_link_libraries(graspgen_${name} PUBLIC ${ARGN})
endfunction()

graspgen_stage(core Eigen3::Eigen Threads::Threads)
target_compile_definitions(graspgen_core PUBLIC GRASPGEN_VERSION="${PROJECT_VERSION}")
graspgen_stage(io graspgen_core yaml-cpp nlohmann_json::nlohmann_json)
graspgen_stage(mesh graspgen_io assimp::assimp fcl)
# the kinematic tree of hands and arms (FK, Jacobian, damped least squares)
graspgen_stage(kinematics graspgen_core)
# contact statics: the friction cones' LPs the planner and the shake share (GLPK)
graspgen_stage(statics graspgen_core graspgen::glpk)
graspgen_stage(hand graspgen_kinematics graspgen_mesh urdfdom::urdfdom_model yaml-cpp fcl)
graspgen_stage(collision graspgen_hand graspgen_mesh fcl)
# the shake test (Bullet): hand and object as rigid bodies, the list's grasps disturbed
graspgen_stage(physics graspgen_hand graspgen_mesh graspgen_statics PkgConfig::BULLET meshoptimizer::meshoptimizer)
graspgen_stage(grasp graspgen_collision graspgen_statics Qhull::qhullcpp Qhull::qhull_r graspgen::glpk)
graspgen_stage(select graspgen_grasp PkgConfig::IPOPT)
# a whole job: the job file and its option tables, the runner (plan, rank, shake, write), shards
graspgen_stage(job graspgen_grasp graspgen_physics)

add_library(graspgen_lib INTERFACE)
target_link_libraries(graspgen_lib INTERFACE graspgen_select graspgen_job)
set_target_properties(graspgen_lib PROPERTIES EXPORT_NAME graspgen)
