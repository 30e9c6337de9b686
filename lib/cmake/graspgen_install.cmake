# `cmake --install build --prefix P`: the stage libraries, the public headers, both executables,
# the shipped hands, objects and jobs, and the CMake package (find_package(graspgen) ->
# graspgen::graspgen). Used by tests/consumer (the ctest `package_consumer`).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# What a user of the library includes: models (hand, object, workspace spheres), the job, the
# planner, the grasp list and the selection. Installed with the headers they include (computed
# below, so a new include is followed); every other header stays private to the source tree.
set(GRASPGEN_PUBLIC_HEADERS
  core/error.hpp core/types.hpp
  hand/hand_model.hpp hand/finger_workspace.hpp mesh/object_model.hpp
  io/job.hpp grasp/grasp_job.hpp grasp/grasp_planner.hpp io/grasp_list.hpp
  select/select_job.hpp select/selector.hpp select/select_run.hpp)

function(graspgen_header_closure out)
  set(todo ${ARGN})
  set(seen)
  while(todo)
    list(POP_FRONT todo h)
    if(h IN_LIST seen)
      continue()
    endif()
    set(file ${PROJECT_SOURCE_DIR}/lib/graspgen/${h})
    if(NOT EXISTS ${file})
      message(FATAL_ERROR "public header graspgen/${h} is missing")
    endif()
    list(APPEND seen ${h})
    set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    file(STRINGS ${file} lines REGEX "^#include \"graspgen/")
    foreach(l ${lines})
      string(REGEX REPLACE "^#include \"graspgen/([^\"]+)\".*" "\\1" inc "${l}")
      list(APPEND todo ${inc})
    endforeach()
  endwhile()
  list(SORT seen)
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
graspgen_header_closure(GRASPGEN_INSTALLED_HEADERS ${GRASPGEN_PUBLIC_HEADERS})
foreach(h ${GRASPGEN_INSTALLED_HEADERS})
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES lib/graspgen/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspgen/${dir})
endforeach()

set(GRASPGEN_STAGES core io mesh hand collision physics grasp select)
list(TRANSFORM GRASPGEN_STAGES PREPEND graspgen_ OUTPUT_VARIABLE stage_targets)
install(TARGETS ${stage_targets} graspgen_lib EXPORT graspgenTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS graspgen graspselect RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY hands objects config DESTINATION ${CMAKE_INSTALL_DATADIR}/graspgen
        PATTERN "*.py" EXCLUDE)

set(cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/graspgen)
set(GRASPGEN_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/graspgen)
install(EXPORT graspgenTargets NAMESPACE graspgen:: DESTINATION ${cmake_dir})
configure_package_config_file(lib/cmake/graspgenConfig.cmake.in ${PROJECT_BINARY_DIR}/graspgenConfig.cmake
                              INSTALL_DESTINATION ${cmake_dir} PATH_VARS GRASPGEN_INSTALL_DATA_DIR)
# 0.x: a minor release may change the API
write_basic_package_version_file(${PROJECT_BINARY_DIR}/graspgenConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/graspgenConfig.cmake ${PROJECT_BINARY_DIR}/graspgenConfigVersion.cmake
        DESTINATION ${cmake_dir})
