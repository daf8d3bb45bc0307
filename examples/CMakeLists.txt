# The examples of the manual (doc/manual/examples.md); each is built and run as a test,
# on a noisy fandisk that the tool makes first.
set(FPS_EXAMPLES
  mesh_smoothing_example
  building_blocks_example
  sharp_edges_example
  patch_example
  parallel_example
  feature_measure_example)

add_test(NAME make_noisy_fandisk
         COMMAND fpsmooth noise ${FPS_TEST_DATA}/data/meshes/fandisk.off noisy_fandisk.off --level 0.2 --seed 1
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(make_noisy_fandisk PROPERTIES FIXTURES_SETUP noisy_fandisk)

foreach(example ${FPS_EXAMPLES})
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE FeaturePreservingSmoothing)
  foreach(support CGAL::TBB_support CGAL::Eigen3_support)
    if(TARGET ${support})
      target_link_libraries(${example} PRIVATE ${support})
    endif()
  endforeach()
  target_compile_options(${example} PRIVATE -Wall -Wextra)
  add_test(NAME ${example} COMMAND ${example} noisy_fandisk.off WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${example} PROPERTIES FIXTURES_REQUIRED noisy_fandisk PASS_REGULAR_EXPRESSION "Done!")
endforeach()
