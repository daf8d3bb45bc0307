# The Python module fpsmooth (pybind11 and numpy from Debian): the library and the tool's
# noise and metrics on numpy arrays. Built into ${CMAKE_BINARY_DIR}/python/fpsmooth, where
# the tests import it; `pip install --no-build-isolation .` builds it with this file too
# (setup.py).
pybind11_add_module(_fpsmooth MODULE fpsmooth_module.cpp)
target_link_libraries(_fpsmooth PRIVATE fpsmooth_tools)
target_compile_options(_fpsmooth PRIVATE -Wall -Wextra)
set(FPS_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/fpsmooth)
set_target_properties(_fpsmooth PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FPS_PYTHON_PACKAGE})
add_custom_command(TARGET _fpsmooth POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/fpsmooth/__init__.py
          ${FPS_PYTHON_PACKAGE}/__init__.py)

if(BUILD_TESTING)
  add_test(NAME python_tests
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FPSMOOTH_BINARY=$<TARGET_FILE:fpsmooth>;FPSMOOTH_TEST_DATA=${FPS_TEST_DATA}/data/meshes")
endif()
