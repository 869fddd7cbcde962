# The Embree simulator; its Embree-free part (src/lkcalib/synthetic/) is a stage of src/.
add_library(lkcalib_sim
  scene.cc
  targets.cc
  kinect_model.cc
  kinect_tile_avx512.cc
  depth_rays.cc
  laser_model.cc
  simulation_config.cc
  simulator.cc
  color_camera.cc
)
target_include_directories(lkcalib_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(lkcalib_sim PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib_sim PUBLIC lkcalib_io lkcalib_synthetic lkcalib_vision embree Threads::Threads
                                   PRIVATE opencv_core opencv_aruco)  # the ChArUco drawing
