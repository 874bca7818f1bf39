# The Python package's tests (pytest, Debian's python3-pytest), one ctest test per file so that ctest
# runs them side by side. Not built with the sanitizers (the package is not: src/python/CMakeLists.txt).
# They compare the package with the command line, so they need both built.
file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_file IN LISTS python_tests)
  get_filename_component(name "${test_file}" NAME_WE)
  add_test(NAME python_${name}
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -s -p no:cacheprovider "${test_file}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${RIDERSIM_PYTHON_DIR};RIDERSIM_CLI=$<TARGET_FILE:ridersim_cli>;RIDERSIM_DATA_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
