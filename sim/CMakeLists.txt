# The Embree simulator; its Embree-free part (sim/synthetic/) is built in any case from
# the top CMakeLists.
add_library(lkcalib_sim
  scene.cc
  targets.cc
  kinect_model.cc
  laser_model.cc
  simulation_config.cc
  simulator.cc
  scip2_emulator.cc
)
target_include_directories(lkcalib_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(lkcalib_sim PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib_sim PUBLIC lkcalib_io lkcalib_sim_synthetic embree Threads::Threads)

# A SCIP 2.0 device on a pty or TCP serving a dataset's scans (sim/scip2_emulator.h).
add_executable(lkcalib-scip2-emulator tools/scip2_emulator_main.cc)
target_compile_options(lkcalib-scip2-emulator PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib-scip2-emulator PRIVATE lkcalib_sim CLI11::CLI11)

# A fakenect dump (Debian libfreenect-bin's replay) of a dataset's raw disparity frames.
add_executable(lkcalib-fakenect-dump tools/fakenect_dump_main.cc)
target_compile_options(lkcalib-fakenect-dump PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib-fakenect-dump PRIVATE lkcalib_io CLI11::CLI11)
