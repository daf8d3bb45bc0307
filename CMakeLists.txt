cmake_minimum_required(VERSION 3.14...3.29)
project(FeaturePreservingSmoothing VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# The tool, the tests, the examples and the benchmarks are built for the processor of the
# machine that builds them: with AVX or AVX-512, the feature-weighted filter runs several
# faces at once in SIMD lanes (include/.../face_statistics_block.h). -ffp-contract=off
# keeps each a * b + c rounded twice, as the scalar code that the lanes must equal bit
# for bit rounds it. The library itself imposes no flag on the projects that use it.
option(FPSMOOTH_NATIVE "Build for this machine's processor (-march=native)" ON)
if(FPSMOOTH_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native FPS_COMPILER_HAS_MARCH_NATIVE)
  if(FPS_COMPILER_HAS_MARCH_NATIVE)
    add_compile_options(-march=native -ffp-contract=off)
  endif()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# A missing build dependency stops here, naming the Debian package that brings it.
function(fps_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: install Debian's ${package} "
                        "(apt-get install --no-install-recommends ${package}), or run scripts/setup.sh")
  endif()
endfunction()
find_package(CGAL QUIET)
fps_require(CGAL_FOUND "CGAL" libcgal-dev)
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

# The header-only library.
add_library(FeaturePreservingSmoothing INTERFACE)
add_library(FeaturePreservingSmoothing::FeaturePreservingSmoothing ALIAS FeaturePreservingSmoothing)
target_include_directories(FeaturePreservingSmoothing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(FeaturePreservingSmoothing INTERFACE cxx_std_17)
target_link_libraries(FeaturePreservingSmoothing INTERFACE CGAL::CGAL)

# The pieces of the command-line tool that the tests use too.
find_package(CLI11 QUIET)
if(NOT TARGET CLI11::CLI11)
  find_path(FPS_CLI11_INCLUDE_DIR CLI/CLI.hpp)
  fps_require(FPS_CLI11_INCLUDE_DIR "CLI11 (CLI/CLI.hpp), the tool's command-line parser" libcli11-dev)
endif()
# The reader and writer (what the fuzz target needs), and the rest of the tool's pieces.
function(fps_tool_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC src)
  target_link_libraries(${name} PUBLIC FeaturePreservingSmoothing)
  foreach(support CGAL::TBB_support CGAL::Eigen3_support)
    if(TARGET ${support})
      target_link_libraries(${name} PUBLIC ${support})
    endif()
  endforeach()
  # our own code builds without warnings
  target_compile_options(${name} PRIVATE -Wall -Wextra)
endfunction()
fps_tool_library(fpsmooth_io src/mesh_io.cpp src/ply_file.cpp src/obj_file.cpp src/off_file.cpp src/stl_file.cpp src/working_copy.cpp src/soup_check.cpp)
fps_tool_library(fpsmooth_tools src/noise.cpp src/metrics.cpp src/demo_cube.cpp src/feature_output.cpp
                 src/smoothing_request.cpp)
target_link_libraries(fpsmooth_tools PUBLIC fpsmooth_io)

add_executable(fpsmooth src/fpsmooth.cpp src/large_pages.cpp)
target_compile_definitions(fpsmooth PRIVATE FPSMOOTH_VERSION="${PROJECT_VERSION}")
target_link_libraries(fpsmooth PRIVATE fpsmooth_tools)
target_compile_options(fpsmooth PRIVATE -Wall -Wextra)
if(TARGET CLI11::CLI11)
  target_link_libraries(fpsmooth PRIVATE CLI11::CLI11)
endif()

# The Python module (python/), when pybind11 and Python's headers are installed; Debian's
# /usr/bin/python3 is the interpreter unless Python_EXECUTABLE says otherwise.
option(FPSMOOTH_PYTHON "Build the Python module fpsmooth" ON)
if(FPSMOOTH_PYTHON)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    set_target_properties(fpsmooth_io fpsmooth_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)
    set(FPS_BUILD_PYTHON TRUE)
  else()
    message(STATUS "pybind11 not found (Debian: pybind11-dev python3-dev): the Python module is not built")
  endif()
endif()

# The man page, generated from the tool's own help by help2man (Debian help2man)
find_program(HELP2MAN help2man)
if(HELP2MAN)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fpsmooth.1
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cmake/make_manpage.sh $<TARGET_FILE:fpsmooth>
            ${CMAKE_CURRENT_BINARY_DIR}/fpsmooth.1
    DEPENDS fpsmooth ${CMAKE_CURRENT_SOURCE_DIR}/cmake/make_manpage.sh
    COMMENT "Generating the fpsmooth man page")
  add_custom_target(fpsmooth_manpage ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/fpsmooth.1)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fpsmooth.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "help2man not found: no man page for fpsmooth")
endif()

include(CTest)
option(FPSMOOTH_EXAMPLES "Build the examples and run them as tests" ON)
# CGAL's data meshes come from Debian's libcgal-demo; extract the ones the tests, the
# examples and the benchmarks (bench/quality.py, bench/end_to_end.py, scripts/figures.sh) use, in every build,
# so that the benchmarks find them after either of the README's commands.
set(CGAL_DATA_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz)
set(FPS_TEST_DATA ${CMAKE_BINARY_DIR}/data)
set(FPS_DATA_MESHES fandisk fandisk_large anchor_dense joint turbine part mech-holes-shark bunny00 armadillo elephant cube
                    tetrahedron patch-13 patch-23 retinal)
list(TRANSFORM FPS_DATA_MESHES REPLACE "(.+)" "data/meshes/\\1.off" OUTPUT_VARIABLE FPS_DATA_PATTERNS)
set(FPS_DATA_MISSING FALSE)
foreach(pattern IN LISTS FPS_DATA_PATTERNS)
  if(NOT EXISTS ${FPS_TEST_DATA}/${pattern})
    set(FPS_DATA_MISSING TRUE)
  endif()
endforeach()
if(EXISTS ${CGAL_DATA_ARCHIVE} AND FPS_DATA_MISSING)
  file(ARCHIVE_EXTRACT INPUT ${CGAL_DATA_ARCHIVE} DESTINATION ${FPS_TEST_DATA} PATTERNS ${FPS_DATA_PATTERNS})
endif()
if(FPS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(BUILD_TESTING)
  add_subdirectory(test)
  if(FPSMOOTH_EXAMPLES)
    add_subdirectory(examples)
  endif()
endif()

# Installation and the package config for find_package(FeaturePreservingSmoothing).
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS FeaturePreservingSmoothing EXPORT FeaturePreservingSmoothingTargets)
install(TARGETS fpsmooth RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(FPS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/FeaturePreservingSmoothing)
install(EXPORT FeaturePreservingSmoothingTargets NAMESPACE FeaturePreservingSmoothing::
        DESTINATION ${FPS_CMAKE_DIR})
configure_package_config_file(cmake/FeaturePreservingSmoothingConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/FeaturePreservingSmoothingConfig.cmake INSTALL_DESTINATION ${FPS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/FeaturePreservingSmoothingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/FeaturePreservingSmoothingConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/FeaturePreservingSmoothingConfigVersion.cmake
        DESTINATION ${FPS_CMAKE_DIR})

# The libFuzzer target (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DFPSMOOTH_FUZZ=ON
option(FPSMOOTH_FUZZ "Build the libFuzzer target fuzz_read_smooth" OFF)
if(FPSMOOTH_FUZZ)
  add_executable(fuzz_read_smooth fuzz/fuzz_read_smooth.cpp)
  target_link_libraries(fuzz_read_smooth PRIVATE fpsmooth_io)
  target_compile_options(fuzz_read_smooth PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_read_smooth PRIVATE -fsanitize=fuzzer)
endif()

# Benchmarks (not tests): Google Benchmark of the building blocks, and the timing program
# behind bench/performance.py. With BUILD_TESTING, CI runs the first once as a smoke run.
option(FPSMOOTH_BENCHMARKS "Build the benchmarks" ON)
find_package(benchmark QUIET)
if(FPSMOOTH_BENCHMARKS AND TARGET benchmark::benchmark AND TARGET CGAL::TBB_support)
  add_executable(benchmark_blocks bench/benchmark_blocks.cpp)
  target_link_libraries(benchmark_blocks PRIVATE fpsmooth_tools benchmark::benchmark)
  add_executable(fpsmooth_perf bench/fpsmooth_perf.cpp src/large_pages.cpp)
  target_link_libraries(fpsmooth_perf PRIVATE fpsmooth_tools)
  foreach(bench benchmark_blocks fpsmooth_perf)
    target_compile_options(${bench} PRIVATE -Wall -Wextra)
  endforeach()
  # Eigen's AVX-512 reductions, inlined into smooth_shape(), trip GCC 12's
  # maybe-uninitialized check (_mm512_extractf64x4_pd of an undefined register)
  target_compile_options(fpsmooth_perf PRIVATE -Wno-maybe-uninitialized)
  if(BUILD_TESTING)
    add_test(NAME benchmark_smoke
             COMMAND benchmark_blocks --benchmark_filter=/5 --benchmark_min_time=0.001)
  endif()
endif()
# bench/other_meshes.py as a smoke run: the data folder's meshes of 150 to 250 faces, one case
if(BUILD_TESTING AND EXISTS ${CGAL_DATA_ARCHIVE} AND EXISTS /usr/bin/python3)
  add_test(NAME other_meshes_smoke
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/other_meshes.py ${CMAKE_BINARY_DIR}
                   --variant=--tangential=0 --faces 150:250 --cases normal:0.1 --seeds 1
                   --archive ${CGAL_DATA_ARCHIVE})
  set_tests_properties(other_meshes_smoke PROPERTIES
                       PASS_REGULAR_EXPRESSION "The variant `--tangential=0` against the default call on [1-9]")
endif()
