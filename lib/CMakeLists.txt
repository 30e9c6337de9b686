# One library; a folder per pipeline stage under graspgen/. New .cpp files are picked up by the glob.
file(GLOB_RECURSE GRASPGEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/graspgen/*.cpp)
add_library(graspgen_lib STATIC ${GRASPGEN_SOURCES})
target_include_directories(graspgen_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GLPK_INCLUDE_DIR})
target_compile_definitions(graspgen_lib PUBLIC GRASPGEN_VERSION="${PROJECT_VERSION}")
target_link_libraries(graspgen_lib PUBLIC
  Eigen3::Eigen assimp::assimp fcl urdfdom::urdfdom_model yaml-cpp
  Qhull::qhullcpp Qhull::qhull_r nlohmann_json::nlohmann_json
  PkgConfig::IPOPT ${GLPK_LIBRARY} Threads::Threads)
