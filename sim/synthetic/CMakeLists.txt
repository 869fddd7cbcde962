# Exact plane-line correspondences of a simulated rig with stated noise (no Embree):
# tests, benchmarks and `lkcalib generate`.
add_library(lkcalib_sim_synthetic synthetic_correspondences.cc target_pose_sampler.cc)
target_include_directories(lkcalib_sim_synthetic PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(lkcalib_sim_synthetic PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib_sim_synthetic PUBLIC lkcalib_correspondences lkcalib_sensor)
