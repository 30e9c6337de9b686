# `cmake --install build --prefix P`: the stage libraries, the public headers, both executables,
# the shipped hands, objects and jobs, and the CMake package (find_package(graspgen) ->
# graspgen::graspgen). Used by tests/consumer (the ctest `package_consumer`).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# What a user of the library includes: models (hand, object, workspace spheres), the job, the
# planner, the grasp list and the selection (runSelection and its result), and the few headers
# these need for their members' types. Every other header stays private to the source tree: the
# search structures behind them are forward-declared (ObjectModel's are in mesh/object_queries.hpp,
# the selector's robot and scene in select/selector.hpp). The list is explicit; configuring fails
# when a listed header includes one that is not listed, and tests/consumer compiles every
# installed header on its own against the install prefix (ctest package_consumer).
set(GRASPGEN_INSTALLED_HEADERS
  # the entry points
  core/error.hpp            # Error (file, place, problem, fix) and Cancelled, thrown by every call
  core/types.hpp            # Vec3, Pose, VecX: the types of every pose and joint vector
  hand/hand_model.hpp       # HandModel, loadHand
  hand/finger_workspace.hpp # HandWorkspace, buildHandWorkspace (the planner's third model)
  mesh/object_model.hpp     # ObjectModel, loadObjectModel, buildObjectModel
  job/job_file.hpp          # readJob
  job/job_options.hpp       # Job, ListOptions, RunOptions, jobKeys (the job file's keys)
  job/job_runner.hpp        # runJob, loadJobModels, JobReport
  grasp/grasp_planner.hpp   # planGrasps, PlannerOptions, PlannerResult
  io/grasp_list.hpp         # Grasp, GraspList, read / write
  io/contact_status.hpp     # ContactStatus of a finger, its written name
  select/select_job.hpp     # SelectJob, readSelectJob
  select/select_run.hpp     # runSelection
  select/select_result.hpp  # SelectSolution, SelectSummary, SelectResult
  # held by value in the entry points' structs
  mesh/triangle_mesh.hpp    # HandModel link shapes, ObjectModel::mesh
  kinematics/kinematic_tree.hpp  # KinematicTree, TreeJoint (HandModel's joints)
  mesh/mesh_io.hpp          # MeshLoadOptions (loadObjectModel)
  mesh/mesh_validation.hpp  # MeshReport (ObjectModel::report)
  mesh/surface_sampling.hpp # SurfaceSample (ObjectModel::samples)
  grasp/planner_options.hpp # PlannerOptions, SurfaceFrameOptions (the job's defaults)
  grasp/motion/motion_options.hpp  # MotionOptions (PlannerOptions::motion)
  hand/workspace_options.hpp  # WorkspaceOptions (the job's defaults)
  physics/shake_options.hpp # ShakeOptions (the job's defaults)
  core/finger_drives.hpp    # FingerDrives (the shake's and the squeeze posture's defaults)
  io/output_name.hpp        # checkOutputName (the job's output.name)
  io/stability_keys.hpp     # StabilityKeys (the job's stability keys)
  grasp/surface_frames.hpp  # SurfaceFrameSampler (PlannerResult::frames)
  grasp/frame_sampler.hpp   # GraspFrameSampler (PlannerResult::frames: the pose of each frame)
  physics/shake_result.hpp  # ShakeSummary (JobReport::shake)
  select/base_ring.hpp      # BasePose (SelectSolution::base)
  select/select_options.hpp # RingSpec (SelectJob::ring), SelectOptions (the selection's defaults)
)
foreach(h ${GRASPGEN_INSTALLED_HEADERS})
  set(file ${PROJECT_SOURCE_DIR}/lib/graspgen/${h})
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "installed header graspgen/${h} (lib/cmake/graspgen_install.cmake) is missing")
  endif()
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(STRINGS ${file} lines REGEX "^#include \"graspgen/")
  foreach(l ${lines})
    string(REGEX REPLACE "^#include \"graspgen/([^\"]+)\".*" "\\1" inc "${l}")
    if(NOT inc IN_LIST GRASPGEN_INSTALLED_HEADERS)
      message(FATAL_ERROR "installed header graspgen/${h} includes graspgen/${inc}, which is not installed: "
                          "forward-declare what it needs, or add graspgen/${inc} to GRASPGEN_INSTALLED_HEADERS "
                          "in lib/cmake/graspgen_install.cmake")
    endif()
  endforeach()
  get_filename_component(dir ${h} DIRECTORY)
  install(FILES lib/graspgen/${h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/graspgen/${dir})
endforeach()

set(GRASPGEN_STAGES core io mesh kinematics statics hand collision physics grasp select job)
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
