cmake_minimum_required(VERSION 3.18)
project(lkcalib VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# No fused multiply-add, ever: the code paths chosen at run time for the CPU (AVX-512 tiles,
# AVX2 clones) must give the portable path's bits, and x86-64's baseline has no FMA to fuse
# into, so this changes nothing there (docs/design.md, "Determinism").
add_compile_options(-ffp-contract=off)

option(LKCALIB_WITH_IPOPT "Build the rt-ipopt solver (coinor-libipopt-dev)" ON)
option(LKCALIB_WITH_EMBREE "Build the simulator in sim/ (libembree-dev)" ON)
option(LKCALIB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(LKCALIB_BUILD_BENCHMARKS "Build the Google Benchmark benchmarks" ON)
# libFuzzer targets of every parser (tests/fuzz/, scripts/fuzz): clang only; the whole
# build is then instrumented for coverage with AddressSanitizer and UBSan.
option(LKCALIB_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
if(LKCALIB_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "lkcalib: LKCALIB_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=address,undefined -fsanitize=fuzzer-no-link
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- Required dependencies -------------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Boost 1.71 REQUIRED)  # header-only Boost.Math
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
# OpenCV: drawing (fusion), board detection and camera calibration (vision: calib3d, the
# contrib aruco module of Debian libopencv-contrib-dev), the real-data test (imgcodecs).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc calib3d aruco)
# Aprilgrid boards (Debian libapriltag-dev): optional, the other boards do without.
pkg_check_modules(APRILTAG IMPORTED_TARGET GLOBAL apriltag)
if(NOT APRILTAG_FOUND)
  message(WARNING "libapriltag not found (Debian libapriltag-dev): aprilgrid boards are refused")
endif()
find_package(JPEG REQUIRED)  # the Kinect toolbox's colour frames: libjpeg directly, as PNG
find_package(PNG REQUIRED)  # depth PNGs: libpng directly (OpenCV imgcodecs pulls GDAL)

# Only the components lkcalib links (no io: its config pulls VTK, whose VTK::mpi target
# needs MPI::MPI_C; the real-data test finds PCL io itself, see tests/).
find_package(PCL 1.10 REQUIRED COMPONENTS common sample_consensus)

# ---- Optional dependencies: switch themselves off, loudly --------------------
set(LKCALIB_HAVE_IPOPT OFF)
if(LKCALIB_WITH_IPOPT)
  pkg_check_modules(IPOPT IMPORTED_TARGET ipopt)
  if(IPOPT_FOUND)
    set(LKCALIB_HAVE_IPOPT ON)
    message(STATUS "lkcalib: Ipopt ${IPOPT_VERSION} found, building rt-ipopt")
  else()
    message(WARNING "lkcalib: Ipopt not found (apt-get install coinor-libipopt-dev); "
                    "the rt-ipopt solver is switched off")
  endif()
endif()

set(LKCALIB_HAVE_EMBREE OFF)
if(LKCALIB_WITH_EMBREE)
  find_package(embree 3 QUIET)
  if(embree_FOUND)
    set(LKCALIB_HAVE_EMBREE ON)
    message(STATUS "lkcalib: Embree ${embree_VERSION} found, building the simulator")
  else()
    message(WARNING "lkcalib: Embree 3 not found (apt-get install libembree-dev); "
                    "the simulator and `lkcalib simulate` are switched off")
  endif()
endif()

add_subdirectory(src)
# Device emulators for the capture tests and users without a device (no Embree).
add_subdirectory(emulators)
if(LKCALIB_HAVE_EMBREE)
  add_subdirectory(sim)
endif()

if(LKCALIB_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(LKCALIB_BUILD_TESTS)
  find_package(GTest)
  if(GTest_FOUND)
    enable_testing()
    add_subdirectory(tests)
  else()
    message(WARNING "lkcalib: GoogleTest not found (libgtest-dev); tests are switched off")
  endif()
endif()
