set(LKCALIB_SOURCES
  lkcalib/geometry/rigid_transform.cc
  lkcalib/calib/types.cc
  lkcalib/calib/linear.cc
  lkcalib/calib/pose_compression.cc
  lkcalib/calib/ceres_common.cc
  lkcalib/calib/translation_only.cc
  lkcalib/calib/rotation_translation.cc
  lkcalib/calib/beam.cc
  lkcalib/calib/observability.cc
  lkcalib/calib/registry.cc
  lkcalib/calib/pose_rejection.cc
  lkcalib/calib/synthetic_correspondences.cc
  lkcalib/eval/metrics.cc
  lkcalib/eval/summary.cc
  lkcalib/eval/calibration_report.cc
  lkcalib/io/atomic_file.cc
  lkcalib/io/yaml_fields.cc
  lkcalib/io/correspondences.cc
  lkcalib/io/transform_yaml.cc
  lkcalib/io/dataset.cc
  lkcalib/extraction/depth_plane.cc
  lkcalib/extraction/laser_line.cc
  lkcalib/extraction/extract.cc
  lkcalib/eval/kruskal_wallis.cc
)
if(LKCALIB_HAVE_IPOPT)
  list(APPEND LKCALIB_SOURCES lkcalib/calib/rotation_translation_ipopt.cc)
endif()

add_library(lkcalib_core ${LKCALIB_SOURCES})
set_target_properties(lkcalib_core PROPERTIES OUTPUT_NAME lkcalib)
target_include_directories(lkcalib_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(lkcalib_core PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib_core PUBLIC Eigen3::Eigen Ceres::ceres yaml-cpp Boost::boost
                                          opencv_core opencv_imgcodecs
                                   PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
                                           ${PCL_SEGMENTATION_LIBRARIES})
target_include_directories(lkcalib_core SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(lkcalib_core PRIVATE ${PCL_DEFINITIONS})
if(LKCALIB_HAVE_IPOPT)
  target_compile_definitions(lkcalib_core PUBLIC LKCALIB_HAVE_IPOPT)
  target_link_libraries(lkcalib_core PRIVATE PkgConfig::IPOPT)
endif()
add_library(lkcalib::lkcalib ALIAS lkcalib_core)

add_executable(lkcalib
  lkcalib/cli/main.cc
  lkcalib/cli/calibrate_command.cc
  lkcalib/cli/generate_command.cc
  lkcalib/cli/extract_command.cc
  lkcalib/cli/experiment_command.cc
)
target_compile_options(lkcalib PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib PRIVATE lkcalib_core CLI11::CLI11)
if(LKCALIB_HAVE_EMBREE)
  # The simulator lives in sim/ (added after src/); its subcommand is built with it.
  target_sources(lkcalib PRIVATE lkcalib/cli/simulate_command.cc)
  target_compile_definitions(lkcalib PRIVATE LKCALIB_HAVE_EMBREE)
  target_link_libraries(lkcalib PRIVATE lkcalib_sim)
endif()
