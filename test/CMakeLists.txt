find_package(GTest REQUIRED)
include(GoogleTest)

# CGAL's data meshes come from Debian's libcgal-demo; extract the ones the tests use.
set(CGAL_DATA_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz)
set(FPS_TEST_DATA ${CMAKE_BINARY_DIR}/data)
if(EXISTS ${CGAL_DATA_ARCHIVE} AND NOT EXISTS ${FPS_TEST_DATA}/data/meshes/fandisk.off)
  file(ARCHIVE_EXTRACT INPUT ${CGAL_DATA_ARCHIVE} DESTINATION ${FPS_TEST_DATA}
       PATTERNS data/meshes/fandisk.off data/meshes/anchor_dense.off data/meshes/joint.off)
endif()

add_executable(fpsmooth_tests
  test_building_blocks.cpp
  test_smoothing.cpp
  test_tool.cpp
  test_robustness.cpp)
target_link_libraries(fpsmooth_tests PRIVATE fpsmooth_tools GTest::gtest_main)
target_compile_options(fpsmooth_tests PRIVATE -Wall -Wextra)
target_compile_definitions(fpsmooth_tests PRIVATE
  FPSMOOTH_BINARY="$<TARGET_FILE:fpsmooth>"
  FPSMOOTH_TEST_DATA="${FPS_TEST_DATA}/data/meshes")
add_dependencies(fpsmooth_tests fpsmooth)
gtest_discover_tests(fpsmooth_tests DISCOVERY_TIMEOUT 60)

# CGAL's mesh_smoothing_example.cpp with feature_preserving_smoothing() in place of
# angle_and_area_smoothing(): a drop-in must compile and run as it is.
add_executable(drop_in_example ${PROJECT_SOURCE_DIR}/examples/mesh_smoothing_example.cpp)
target_link_libraries(drop_in_example PRIVATE FeaturePreservingSmoothing)
add_test(NAME drop_in_example
         COMMAND drop_in_example ${FPS_TEST_DATA}/data/meshes/anchor_dense.off 5
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(drop_in_example PROPERTIES PASS_REGULAR_EXPRESSION "Done!")
