# A project outside the tree that uses the installed package, as a user would.
cmake_minimum_required(VERSION 3.14)
project(consumer CXX)
find_package(FeaturePreservingSmoothing 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE FeaturePreservingSmoothing::FeaturePreservingSmoothing)
