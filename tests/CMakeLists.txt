include(GoogleTest)

# One test binary a folder of src/, mirroring it.
function(lkcalib_test name)
  cmake_parse_arguments(TEST "" "" "PROPERTIES" ${ARGN})
  add_executable(${name} ${TEST_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE lkcalib_experiment lkcalib_synthetic GTest::gtest
                                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LKCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LKCALIB_BINARY="$<TARGET_FILE:lkcalib>")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${name} lkcalib)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 ${TEST_PROPERTIES})
endfunction()

lkcalib_test(geometry_test geometry/rigid_transform_test.cc geometry/depth_correction_test.cc)
# One test file a solver in calib/solvers/ (README, "Adding a solver").
file(GLOB LKCALIB_SOLVER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/calib/solvers/*_test.cc)
lkcalib_test(calib_test
  ${LKCALIB_SOLVER_TESTS}
  calib/linear_test.cc
  calib/nonlinear_test.cc
  calib/cost_functions_test.cc
  calib/observability_test.cc
  calib/prior_solver_test.cc
  calib/rig_test.cc
  calib/depth_unit_registration_test.cc
  calib/plane_covariance_test.cc
  calib/pose_planning_test.cc
  calib/pose_rejection_test.cc
  calib/registry_test.cc
  calib/solver_test.cc
  # Rig.TheCovariancesHoldOverManyCaptures takes 9 s in Release and timed out at the default
  # 120 s under the sanitizers on a loaded 2-core machine.
  PROPERTIES TIMEOUT 300)
lkcalib_test(eval_test eval/summary_test.cc eval/metrics_test.cc eval/kruskal_wallis_test.cc
  eval/calibration_report_test.cc)
# The camera model against OpenCV's projections (the reference of both distortion models).
lkcalib_test(sensor_test sensor/pinhole_camera_test.cc sensor/laser_noise_test.cc
             sensor/depth_unit_test.cc)
target_link_libraries(sensor_test PRIVATE opencv_calib3d)
lkcalib_test(extraction_test extraction/extraction_test.cc extraction/floor_plane_test.cc
             extraction/target_search_test.cc extraction/pcl_plane_model_test.cc)
# PclPlaneModel's count against PCL's own.
target_include_directories(extraction_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(extraction_test PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(extraction_test PRIVATE pcl_common pcl_sample_consensus)
lkcalib_test(io_test io/correspondences_test.cc io/atomic_file_test.cc io/calibration_test.cc
             io/dataset_test.cc io/camera_info_yaml_test.cc io/target_test.cc io/color_png_test.cc
             io/calibration_export_test.cc io/yaml_section_test.cc io/prior_file_test.cc
             io/depth_unit_file_test.cc io/jpeg_test.cc)
# The URDF export parsed back by urdfdom, the parser ROS uses (Debian liburdfdom-dev).
find_package(urdfdom REQUIRED)
target_link_libraries(io_test PRIVATE urdfdom::urdfdom_model)
# Colour PNGs against OpenCV's decoder.
target_link_libraries(io_test PRIVATE opencv_imgcodecs opencv_imgproc)
lkcalib_test(cli_test cli/calibrate_command_test.cc cli/calibrate_camera_frame_test.cc
             cli/plan_command_test.cc)
lkcalib_test(fusion_test fusion/fuse_scan_test.cc fusion/fusion_metrics_test.cc)
target_link_libraries(fusion_test PRIVATE lkcalib_fusion)
lkcalib_test(import_test import/import_test.cc import/rosbag2_sqlite_test.cc
             import/color_messages_test.cc import/kinect_toolbox_import_test.cc)
target_link_libraries(import_test PRIVATE lkcalib_import SQLite::SQLite3 opencv_imgcodecs)
# The real Kinect's 46 frames are imported and searched (about 35 s in Release, several
# times that under the sanitizers): a longer timeout than the default 120 s.
lkcalib_test(real_data_test real_data/acfr_degeneracy_test.cc real_data/pcd_reader_test.cc
             real_data/kinect_herrera_search_test.cc real_data/kinect_herrera_rig_test.cc
             PROPERTIES TIMEOUT 600)
# PCD files through PCL io, whose config pulls VTK; VTK::mpi needs MPI::MPI_C, so MPI is
# found first (a fresh machine fails to configure otherwise: docs/design.md, "Dependencies").
find_package(MPI COMPONENTS C)
find_package(PCL 1.10 REQUIRED COMPONENTS common io)
target_link_libraries(real_data_test PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES})
target_include_directories(real_data_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(real_data_test PRIVATE lkcalib_import)

if(LKCALIB_BUILD_BENCHMARKS)
  find_package(benchmark)
  if(benchmark_FOUND)
    add_executable(calib_benchmark benchmarks/calib_benchmark.cc)
    target_link_libraries(calib_benchmark PRIVATE lkcalib_experiment lkcalib_synthetic
                                                  benchmark::benchmark)
    target_include_directories(calib_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    add_executable(fusion_benchmark benchmarks/fusion_benchmark.cc)
    target_link_libraries(fusion_benchmark PRIVATE lkcalib_fusion benchmark::benchmark)
    target_include_directories(fusion_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  else()
    message(WARNING "lkcalib: Google Benchmark not found (libbenchmark-dev); benchmarks are off")
  endif()
endif()

if(LKCALIB_HAVE_EMBREE)
  lkcalib_test(pipeline_cli_test cli/extract_experiment_command_test.cc cli/rig_command_test.cc
               cli/extract_target_search_test.cc cli/report_command_test.cc)
  # Imports compared with the simulated capture the recordings were written from.
  lkcalib_test(import_cli_test cli/import_command_test.cc cli/import_bag_quirks_test.cc
               cli/import_color_test.cc)
  lkcalib_test(fuse_cli_test cli/fuse_command_test.cc)
  # Four rendered captures in one test: minutes under the sanitizers.
  lkcalib_test(rig_planes_cli_test cli/rig_planes_command_test.cc PROPERTIES TIMEOUT 600)
  # lkcalib record against fakenect and the SCIP 2.0 emulator (emulators/).
  lkcalib_test(record_cli_test cli/record_command_test.cc PROPERTIES RESOURCE_LOCK pty)
  add_dependencies(record_cli_test lkcalib-scip2-emulator lkcalib-fakenect-dump)
  # The colour camera's end-to-end tests simulate 48 poses a camera (30 s for three
  # cameras here; several times that under the sanitizers).
  lkcalib_test(sim_test sim/kinect_model_test.cc sim/kinect_tile_test.cc sim/laser_model_test.cc
               sim/simulator_test.cc sim/color_camera_test.cc PROPERTIES TIMEOUT 900)
  # The sensor report (experiments/sensors.yaml) against its tolerances and results/sensors/.
  lkcalib_test(sensor_report_test experiments/sensor_report_test.cc)
  # The fusion experiment (experiments/fusion*.yaml) against issue 13 and results/fusion*/.
  lkcalib_test(fusion_experiment_test experiments/fusion_experiment_test.cc)
  target_link_libraries(sim_test PRIVATE lkcalib_sim)
  if(benchmark_FOUND)
    add_executable(sim_benchmark benchmarks/sim_benchmark.cc)
    target_link_libraries(sim_benchmark PRIVATE lkcalib_sim benchmark::benchmark)
    target_compile_definitions(sim_benchmark PRIVATE LKCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_executable(trial_benchmark benchmarks/trial_benchmark.cc)
    target_link_libraries(trial_benchmark PRIVATE lkcalib_experiment lkcalib_sim benchmark::benchmark)
    target_compile_definitions(trial_benchmark PRIVATE LKCALIB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()

if(LKCALIB_HAVE_EMBREE)
  add_test(NAME ExperimentPaper.TablesCheckAndMatchCommittedResults
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments/run_paper_experiment.sh
                   $<TARGET_FILE:lkcalib> ${PROJECT_SOURCE_DIR})
  set_tests_properties(ExperimentPaper.TablesCheckAndMatchCommittedResults PROPERTIES TIMEOUT 300)
  # rt-depth on the committed real-unit experiment (issue 10's thresholds).
  add_test(NAME ExperimentPaper.RtDepthFindsTheUnitAndTheExtrinsic
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/check_depth_unit.py
                   ${PROJECT_SOURCE_DIR}/results/paper)
  # auto on the committed unit_error sweep (issue 22: within 10 % of the better model).
  add_test(NAME SweepUnitError.AutoIsWithinTenPercentOfTheBetterModel
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/check_unit_choice.py
                   ${PROJECT_SOURCE_DIR}/results/sweeps/unit_error)
  # plan's poses against random ones on the committed guidance sweep (issue 22).
  add_test(NAME SweepGuidance.PlannedPosesNeedFewerAndThePredictedSigmaHolds
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/check_guidance.py
                   ${PROJECT_SOURCE_DIR}/results/sweeps/guidance)
  # Sweeps: the same bytes on 1 or 2 threads, in shards, killed and resumed.
  add_test(NAME Sweep.AnalyticSameBytesOnThreadsShardsAndResume
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments/sweep_determinism.sh
                   $<TARGET_FILE:lkcalib> ${CMAKE_CURRENT_SOURCE_DIR}/data/sweeps/tiny_analytic.yaml 40)
  add_test(NAME Sweep.SimulatedSameBytesOnThreadsAndShards
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments/sweep_determinism.sh
                   $<TARGET_FILE:lkcalib> ${CMAKE_CURRENT_SOURCE_DIR}/data/sweeps/tiny_sim.yaml)
  # The committed Cramer-Rao sweep: efficiencies and slopes (deliverable 3 of the sweep issue).
  add_test(NAME Sweep.CrlbAnalyticEfficiencyAndSlopes
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/experiments/check_sweep.py
                   ${PROJECT_SOURCE_DIR}/results/sweeps/crlb_analytic/summary.csv)
  add_test(NAME Sweep.PairedFindingsSameBytesOnThreadsAndShards
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments/sweep_determinism.sh
                   $<TARGET_FILE:lkcalib> ${CMAKE_CURRENT_SOURCE_DIR}/data/sweeps/tiny_findings.yaml)
  set_tests_properties(Sweep.AnalyticSameBytesOnThreadsShardsAndResume
                       Sweep.SimulatedSameBytesOnThreadsAndShards
                       Sweep.PairedFindingsSameBytesOnThreadsAndShards PROPERTIES TIMEOUT 200)
  # A 2-task Slurm array on a one-node cluster started by the test (skipped without root).
  add_test(NAME Sweep.SlurmArrayMergedGivesTheUnshardedBytes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiments/slurm_sweep.sh $<TARGET_FILE:lkcalib>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data/sweeps/tiny_sim.yaml)
  set_tests_properties(Sweep.SlurmArrayMergedGivesTheUnshardedBytes PROPERTIES
                       TIMEOUT 200 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
  lkcalib_test(sweep_test experiments/sweep_test.cc)
  # The SCIP 2.0 driver against the emulator (pty and TCP).
  # A pty a vanished device gives back can be taken by another test's emulator: the tests
  # that open ptys never run side by side.
  lkcalib_test(capture_test capture/scip2_test.cc PROPERTIES RESOURCE_LOCK pty)
  target_link_libraries(capture_test PRIVATE lkcalib_capture lkcalib_scip2_emulator lkcalib_sim)
  find_package(SQLite3 REQUIRED)  # the test edits a store (src/CMakeLists.txt finds it too)
  target_link_libraries(sweep_test PRIVATE lkcalib_sim SQLite::SQLite3)
endif()

# The layering of the stages (src/CMakeLists.txt): no upward include, no include cycle.
add_test(NAME Architecture.StagesIncludeOnlyTheStagesBelowThem
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py
                 ${PROJECT_SOURCE_DIR})
# The README's speed tables are what results/benchmarks/ says (scripts/bench writes both).
add_test(NAME Readme.SpeedTablesAreTheBenchmarkRuns
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/bench_tables.py --check
                 ${PROJECT_SOURCE_DIR}/README.md)
# Board detection on boards rendered through a distorted camera (testing/board_images.h).
lkcalib_test(vision_test vision/board_detection_test.cc vision/board_pose_test.cc
             vision/intrinsics_calibration_test.cc)
target_link_libraries(vision_test PRIVATE lkcalib_vision opencv_aruco opencv_core)
if(APRILTAG_FOUND)
  target_compile_definitions(vision_test PRIVATE LKCALIB_HAVE_APRILTAG)
endif()
