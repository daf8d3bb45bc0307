# A project outside the tree that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.14)
project(consumer CXX)
set(FPS_REQUIRED_VERSION 0.1 CACHE STRING "the package version this consumer asks for")
find_package(FeaturePreservingSmoothing ${FPS_REQUIRED_VERSION} REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE FeaturePreservingSmoothing::FeaturePreservingSmoothing)
