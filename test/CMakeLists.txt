find_package(GTest QUIET)
fps_require(GTest_FOUND "GoogleTest" libgtest-dev)
include(GoogleTest)

add_executable(fpsmooth_tests
  test_building_blocks.cpp
  test_smoothing.cpp
  test_tool.cpp
  test_reading.cpp
  test_file_attributes.cpp
  test_metrics.cpp
  test_robustness.cpp
  test_do_no_harm.cpp
  test_face_statistics_lanes.cpp)
target_link_libraries(fpsmooth_tests PRIVATE fpsmooth_tools GTest::gtest_main)
target_compile_options(fpsmooth_tests PRIVATE -Wall -Wextra)
target_compile_definitions(fpsmooth_tests PRIVATE
  FPSMOOTH_BINARY="$<TARGET_FILE:fpsmooth>"
  FPSMOOTH_TEST_DATA="${FPS_TEST_DATA}/data/meshes"
  FPSMOOTH_FUZZ_CORPUS="${CMAKE_SOURCE_DIR}/fuzz/corpus")
add_dependencies(fpsmooth_tests fpsmooth)
# any FaceGraph: the smoothing is tested on an OpenMesh TriMesh too (Debian libopenmesh-dev)
option(FPSMOOTH_TEST_OPENMESH "Test on OpenMesh's TriMesh as well" ON)
if(FPSMOOTH_TEST_OPENMESH)
  find_package(OpenMesh CONFIG QUIET) # its own config, not CGAL's FindOpenMesh module
  fps_require(OpenMesh_FOUND "OpenMesh (tested as a FaceGraph; -DFPSMOOTH_TEST_OPENMESH=OFF skips it)"
              libopenmesh-dev)
  target_link_libraries(fpsmooth_tests PRIVATE OpenMeshCore)
  target_compile_definitions(fpsmooth_tests PRIVATE FPSMOOTH_TEST_OPENMESH _USE_MATH_DEFINES)
  # OpenMesh's PropertyT<Vec3d>::push_back() appends a default (uninitialised) Vec3d
  set_source_files_properties(test_smoothing.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
gtest_discover_tests(fpsmooth_tests DISCOVERY_TIMEOUT 60)

# The lanes against the scalar path again, compiled with floating-point contraction on
# (fused multiply-adds where the target has them), which the headers must survive: the
# kernel headers turn contraction off for their own code (face_statistics_block.h).
add_executable(fpsmooth_lane_tests_contracted test_face_statistics_lanes.cpp)
target_link_libraries(fpsmooth_lane_tests_contracted PRIVATE FeaturePreservingSmoothing GTest::gtest_main)
target_compile_options(fpsmooth_lane_tests_contracted PRIVATE -ffp-contract=fast)
gtest_discover_tests(fpsmooth_lane_tests_contracted TEST_PREFIX "contracted." DISCOVERY_TIMEOUT 60)
