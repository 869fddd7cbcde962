# One library a stage, each linking only to the stages below it (docs/design.md, "Stages and
# data flow"); tests/architecture/ checks that no source includes a
# stage it does not link.
#
#   common <- geometry <- correspondences <- calib <- eval
#          \            \- sensor <- extraction      \
#           \- io (geometry, correspondences, sensor)  experiment (all; sim when built)
#   synthetic (geometry, correspondences, sensor); sim/ (sensor, io, synthetic; Embree)
#   emulators/ (io)

# The git revision of the source tree, at configure time; configuring again (which a
# commit triggers through the dependency on .git/HEAD and the branch ref) refreshes it.
set(LKCALIB_GIT_REVISION unknown)
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${PROJECT_SOURCE_DIR}" rev-parse HEAD
                  OUTPUT_VARIABLE LKCALIB_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE git_status ERROR_QUIET)
  if(NOT git_status EQUAL 0)
    set(LKCALIB_GIT_REVISION unknown)
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/.git/HEAD")
  file(READ "${PROJECT_SOURCE_DIR}/.git/HEAD" git_head)
  if(git_head MATCHES "^ref: ([^\n]+)")
    if(EXISTS "${PROJECT_SOURCE_DIR}/.git/${CMAKE_MATCH_1}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                   "${PROJECT_SOURCE_DIR}/.git/${CMAKE_MATCH_1}")
    endif()
  endif()
endif()
configure_file(lkcalib/common/version.h.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/lkcalib/common/version.h" @ONLY)

function(lkcalib_stage name)
  cmake_parse_arguments(STAGE "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${STAGE_SOURCES})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_link_libraries(${name} PUBLIC ${STAGE_PUBLIC} PRIVATE ${STAGE_PRIVATE})
endfunction()

add_library(lkcalib_common INTERFACE)
target_include_directories(lkcalib_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}
                                                    ${CMAKE_CURRENT_BINARY_DIR}/generated)

lkcalib_stage(lkcalib_geometry SOURCES lkcalib/geometry/rigid_transform.cc
              PUBLIC lkcalib_common Eigen3::Eigen)
lkcalib_stage(lkcalib_correspondences SOURCES lkcalib/correspondences/pose_observation.cc
              PUBLIC lkcalib_geometry)
lkcalib_stage(lkcalib_sensor SOURCES lkcalib/sensor/region_of_interest.cc lkcalib/sensor/laser_scan.cc
              lkcalib/sensor/laser_noise.cc
              lkcalib/sensor/pinhole_camera.cc lkcalib/sensor/depth_unit.cc PUBLIC lkcalib_common Eigen3::Eigen)
# Exact plane-line correspondences of a simulated rig with stated noise, and the one
# target pose sampler (no Embree): tests, benchmarks, sweeps and `lkcalib generate`.
lkcalib_stage(lkcalib_synthetic
  SOURCES lkcalib/synthetic/synthetic_correspondences.cc lkcalib/synthetic/target_pose_sampler.cc
  PUBLIC lkcalib_correspondences lkcalib_sensor)
lkcalib_stage(lkcalib_io
  SOURCES lkcalib/io/atomic_file.cc lkcalib/io/yaml_fields.cc lkcalib/io/yaml_section.cc lkcalib/io/geometry_yaml.cc
          lkcalib/io/calibration.cc lkcalib/io/calibration_export.cc
          lkcalib/io/correspondences.cc lkcalib/io/dataset.cc lkcalib/io/dataset_write.cc
          lkcalib/io/pose_depth.cc
          lkcalib/io/dataset_files.cc
          lkcalib/io/png.cc lkcalib/io/camera_info_yaml.cc lkcalib/io/target.cc lkcalib/io/csv.cc
          lkcalib/io/prior_file.cc lkcalib/io/depth_unit_file.cc lkcalib/io/jpeg.cc
  PUBLIC lkcalib_correspondences lkcalib_sensor yaml-cpp
  PRIVATE PNG::PNG JPEG::JPEG)

# The solvers: every file pair in calib/solvers/ (README, "Adding a solver").
file(GLOB LKCALIB_SOLVER_SOURCES CONFIGURE_DEPENDS lkcalib/calib/solvers/*.cc)
if(NOT LKCALIB_HAVE_IPOPT)
  list(FILTER LKCALIB_SOLVER_SOURCES EXCLUDE REGEX "_ipopt\\.cc$")
endif()
lkcalib_stage(lkcalib_calib
  SOURCES lkcalib/calib/solver.cc lkcalib/calib/pose_compression.cc lkcalib/calib/ceres_common.cc
          lkcalib/calib/observability.cc lkcalib/calib/cramer_rao_bound.cc
          lkcalib/calib/pose_planning.cc
          lkcalib/calib/registry.cc
          lkcalib/calib/robust_estimation.cc lkcalib/calib/pose_rejection.cc lkcalib/calib/prior_solver.cc
          lkcalib/calib/plane_covariance.cc lkcalib/calib/plane_registration.cc lkcalib/calib/rig.cc
          lkcalib/calib/depth_unit_registration.cc
          lkcalib/calib/rig_joint.cc
          ${LKCALIB_SOLVER_SOURCES}
  PUBLIC lkcalib_correspondences Ceres::ceres)
if(LKCALIB_HAVE_IPOPT)
  target_compile_definitions(lkcalib_calib PUBLIC LKCALIB_HAVE_IPOPT)
  target_link_libraries(lkcalib_calib PRIVATE PkgConfig::IPOPT)
endif()

lkcalib_stage(lkcalib_eval
  SOURCES lkcalib/eval/metrics.cc lkcalib/eval/summary.cc lkcalib/eval/kruskal_wallis.cc
          lkcalib/eval/tables.cc lkcalib/eval/calibration_report.cc lkcalib/eval/findings.cc
          lkcalib/eval/rig_report.cc
  PUBLIC lkcalib_calib Boost::boost)

# Only the PCL libraries RANSAC needs: no VTK, no PCL io (start-up time, README).
lkcalib_stage(lkcalib_extraction
  SOURCES lkcalib/extraction/depth_plane.cc lkcalib/extraction/laser_line.cc
          lkcalib/extraction/extract.cc lkcalib/extraction/floor_plane.cc
          lkcalib/extraction/target_search.cc
  PUBLIC lkcalib_correspondences lkcalib_sensor
  PRIVATE pcl_common pcl_sample_consensus)
target_include_directories(lkcalib_extraction SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(lkcalib_extraction PRIVATE ${PCL_DEFINITIONS})

lkcalib_stage(lkcalib_experiment
  SOURCES lkcalib/experiment/config.cc
          lkcalib/experiment/reference.cc lkcalib/experiment/runner.cc
          lkcalib/experiment/report.cc lkcalib/experiment/provenance.cc
          lkcalib/experiment/experiment.cc lkcalib/experiment/guidance.cc
  PUBLIC lkcalib_pipeline lkcalib_io lkcalib_eval lkcalib_extraction lkcalib_synthetic)
target_include_directories(lkcalib_experiment SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})

# The dataset-level drivers every command and experiment composes (docs/design.md):
# extract a dataset, calibrate correspondences, fuse a dataset, the record session.
lkcalib_stage(lkcalib_pipeline
  SOURCES lkcalib/pipeline/extract_dataset.cc lkcalib/pipeline/calibrate_correspondences.cc
          lkcalib/pipeline/fuse_dataset.cc lkcalib/pipeline/record_session.cc
          lkcalib/pipeline/laser_noise_dataset.cc lkcalib/pipeline/extract_color.cc
          lkcalib/pipeline/color_overlay.cc lkcalib/pipeline/camera_intrinsics.cc
          lkcalib/pipeline/calibrate_rig.cc lkcalib/pipeline/calibrate_planes_rig.cc
          lkcalib/pipeline/html_report.cc
          lkcalib/pipeline/capture_guide.cc lkcalib/pipeline/plan_capture.cc
          ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cc
  PUBLIC lkcalib_io lkcalib_eval lkcalib_extraction lkcalib_fusion lkcalib_capture lkcalib_vision
  PRIVATE opencv_core opencv_imgproc)
target_include_directories(lkcalib_pipeline SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
# The report page's assets as byte arrays (pipeline/report_assets.h): uPlot, vendored from
# npm into third_party/uplot, and the page's script. Rewritten when an asset changes.
set(LKCALIB_REPORT_ASSETS ${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.iife.min.js
                          ${PROJECT_SOURCE_DIR}/third_party/uplot/uPlot.min.css
                          ${CMAKE_CURRENT_SOURCE_DIR}/lkcalib/pipeline/report_page.js)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${LKCALIB_REPORT_ASSETS})
set(LKCALIB_ASSETS_CC "// Generated by src/CMakeLists.txt from the report page's assets.\n")
string(APPEND LKCALIB_ASSETS_CC "#include \"lkcalib/pipeline/report_assets.h\"\n\n#include <stdexcept>\n\n")
string(APPEND LKCALIB_ASSETS_CC "namespace lkcalib {\nnamespace {\n")
set(LKCALIB_ASSET_TABLE "")
set(asset_index 0)
foreach(asset ${LKCALIB_REPORT_ASSETS})
  get_filename_component(asset_name ${asset} NAME)
  file(READ ${asset} asset_hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," asset_hex "${asset_hex}")
  string(APPEND LKCALIB_ASSETS_CC "const unsigned char kAsset${asset_index}[] = {${asset_hex}};\n")
  string(APPEND LKCALIB_ASSET_TABLE
         "  if (name == \"${asset_name}\") return {reinterpret_cast<const char*>(kAsset${asset_index}), sizeof(kAsset${asset_index})};\n")
  math(EXPR asset_index "${asset_index} + 1")
endforeach()
string(APPEND LKCALIB_ASSETS_CC "}  // namespace\n\nstd::string ReportAsset(const std::string& name) {\n"
       "${LKCALIB_ASSET_TABLE}  throw std::logic_error(\"no report asset \" + name);\n}\n\n}  // namespace lkcalib\n")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cc.new "${LKCALIB_ASSETS_CC}")
configure_file(${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cc.new
               ${CMAKE_CURRENT_BINARY_DIR}/generated/report_assets.cc COPYONLY)
if(LKCALIB_HAVE_EMBREE)
  # The simulator lives in sim/ (added after src/): experiments can simulate their targets.
  target_compile_definitions(lkcalib_experiment PRIVATE LKCALIB_HAVE_EMBREE)
  target_sources(lkcalib_experiment PRIVATE lkcalib/experiment/sensor_report.cc
                                            lkcalib/experiment/sensor_report_config.cc
                                            lkcalib/experiment/sensor_measurement.cc
                                            lkcalib/experiment/trial.cc lkcalib/experiment/sweep.cc
                                            lkcalib/experiment/sweep_config.cc
                                            lkcalib/experiment/sweep_store.cc
                                            lkcalib/experiment/sweep_outputs.cc
                                            lkcalib/experiment/sqlite_database.cc
                                            lkcalib/experiment/fusion_experiment.cc)
  target_link_libraries(lkcalib_experiment PUBLIC lkcalib_fusion)
  # Sweeps commit every trial to SQLite (Debian libsqlite3-dev).
  find_package(SQLite3 REQUIRED)
  target_link_libraries(lkcalib_experiment PRIVATE lkcalib_sim embree SQLite::SQLite3)
endif()

# Fusion of depth into the laser scan (the paper's Section 4).
lkcalib_stage(lkcalib_fusion
  SOURCES lkcalib/fusion/fuse_scan.cc lkcalib/fusion/fusion_metrics.cc
          lkcalib/fusion/fusion_figures.cc lkcalib/fusion/fused_pose.cc
  PUBLIC lkcalib_geometry lkcalib_sensor
  # Drawing only (imgproc); the PNGs are encoded by io/png.h: imgcodecs pulls GDAL.
  PRIVATE opencv_core opencv_imgproc)
# FuseScan's row loop is branch-free selects; GCC turns them into vector blends only when
# computing both sides may not trap (no FP exceptions are used; values are unchanged).
set_source_files_properties(lkcalib/fusion/fuse_scan.cc PROPERTIES COMPILE_OPTIONS -fno-trapping-math)

# The colour camera: board detection (OpenCV chessboard and ChArUco, libapriltag's
# aprilgrids), board poses, intrinsics (docs/design.md).
lkcalib_stage(lkcalib_vision
  SOURCES lkcalib/vision/board_detection.cc lkcalib/vision/aprilgrid_detection.cc
          lkcalib/vision/board_pose.cc lkcalib/vision/intrinsics_calibration.cc
  PUBLIC lkcalib_io lkcalib_geometry lkcalib_sensor
  PRIVATE opencv_core opencv_imgproc opencv_calib3d opencv_aruco)
if(APRILTAG_FOUND)
  target_compile_definitions(lkcalib_vision PRIVATE LKCALIB_HAVE_APRILTAG)
  # apriltag_to_image's image_u8_destroy is in the utils library.
  target_link_libraries(lkcalib_vision PRIVATE PkgConfig::APRILTAG apriltag-utils)
endif()

# Capture from devices: SCIP 2.0 lasers (POSIX serial and TCP).
# Kinect v1 through libfreenect (Debian libfreenect-dev; linked dynamically, so that
# Debian's fakenect can replay a dump through the same calls).
pkg_check_modules(FREENECT REQUIRED IMPORTED_TARGET libfreenect)
lkcalib_stage(lkcalib_capture
  SOURCES lkcalib/capture/scip2_protocol.cc lkcalib/capture/scip2_laser.cc
          lkcalib/capture/freenect_kinect.cc
  PUBLIC lkcalib_sensor lkcalib_io
  PRIVATE PkgConfig::FREENECT)

# Imports of recordings and files: a stage of their own (docs/design.md), so
# that io, which every stage links, does not pull rosbag_storage and Boost).
# ROS1 bags through Debian's rosbag_storage and sensor_msgs (catkin CMake configs; their
# .pc files are broken). Catkin's config runs Python: the Debian interpreter, so that an
# interpreter first on PATH without Debian's python3 modules does not break configuring.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(rosbag_storage REQUIRED)
find_package(sensor_msgs REQUIRED)
# rosbag_storage's config leaves out the message (de)serialisation it uses.
find_package(roscpp_serialization REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(roslz4 REQUIRED)
# ROS 2 bags in rosbag2's sqlite3 storage (Debian libsqlite3-dev).
find_package(SQLite3 REQUIRED)
lkcalib_stage(lkcalib_import
  SOURCES lkcalib/import/ros_messages.cc lkcalib/import/pose_split.cc
          lkcalib/import/imported_dataset.cc lkcalib/import/stream_import.cc
          lkcalib/import/cdr.cc lkcalib/import/mcap_recording.cc lkcalib/import/ros1_bag.cc
          lkcalib/import/rosbag2_sqlite.cc lkcalib/import/color_messages.cc
          lkcalib/import/ros1_bag_check.cc
          lkcalib/import/file_import.cc lkcalib/import/pcd_scan.cc lkcalib/import/import_request.cc
          lkcalib/import/kinect_toolbox_import.cc
  PUBLIC lkcalib_io
  PRIVATE ${rosbag_storage_LIBRARIES} ${roscpp_serialization_LIBRARIES}
          ${roslz4_LIBRARIES} PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB BZip2::BZip2
          SQLite::SQLite3)
target_include_directories(lkcalib_import SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS}
                                                         ${roscpp_serialization_INCLUDE_DIRS}
                                                         ${roslz4_INCLUDE_DIRS}
                                                         ${sensor_msgs_INCLUDE_DIRS})

add_executable(lkcalib
  lkcalib/cli/main.cc
  lkcalib/cli/calibrate_command.cc
  lkcalib/cli/generate_command.cc
  lkcalib/cli/extract_command.cc
  lkcalib/cli/experiment_command.cc
  lkcalib/cli/record_command.cc
  lkcalib/cli/export_command.cc
  lkcalib/cli/import_command.cc
  lkcalib/cli/fuse_command.cc
  lkcalib/cli/laser_noise_command.cc
  lkcalib/cli/overlay_command.cc
  lkcalib/cli/camera_intrinsics_command.cc
  lkcalib/cli/rig_command.cc
  lkcalib/cli/plan_command.cc
  lkcalib/cli/report_command.cc
)
target_compile_options(lkcalib PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib PRIVATE lkcalib_experiment lkcalib_pipeline lkcalib_synthetic lkcalib_capture
                                      lkcalib_import lkcalib_fusion
                                      CLI11::CLI11)
if(LKCALIB_HAVE_EMBREE)
  target_sources(lkcalib PRIVATE lkcalib/cli/simulate_command.cc lkcalib/cli/sweep_command.cc)
  target_compile_definitions(lkcalib PRIVATE LKCALIB_HAVE_EMBREE)
  target_link_libraries(lkcalib PRIVATE lkcalib_sim)
endif()
