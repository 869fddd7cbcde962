# A SCIP 2.0 device (Hokuyo URG) on a pty or TCP serving scans (scip2_emulator.h), as a
# library for the capture tests and as a tool serving a dataset's scans.
add_library(lkcalib_scip2_emulator scip2_emulator.cc)
target_include_directories(lkcalib_scip2_emulator PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(lkcalib_scip2_emulator PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib_scip2_emulator PUBLIC Threads::Threads)

add_executable(lkcalib-scip2-emulator scip2_emulator_main.cc)
target_compile_options(lkcalib-scip2-emulator PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib-scip2-emulator PRIVATE lkcalib_scip2_emulator lkcalib_io CLI11::CLI11)

# A fakenect dump (Debian libfreenect-bin's replay) of a dataset's raw disparity frames.
add_executable(lkcalib-fakenect-dump fakenect_dump_main.cc)
target_compile_options(lkcalib-fakenect-dump PRIVATE -Wall -Wextra)
target_link_libraries(lkcalib-fakenect-dump PRIVATE lkcalib_io CLI11::CLI11)
