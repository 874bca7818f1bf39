# The Python package `ridersim`: a pybind11 extension (ridersim._ridersim) over the libraries, and a thin
# pure-Python layer (ridersim/__init__.py) that turns its arrays into pandas DataFrames. Built for
# Debian's /usr/bin/python3, whose NumPy, pandas and pybind11 are Debian packages.
#
# The package is assembled in the build tree, <build>/python/ridersim/, which setup.sh puts on
# /usr/bin/python3's path with a .pth file (src/python/README.md).
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the package is built for")
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(RIDERSIM_PYTHON_DIR "${CMAKE_BINARY_DIR}/python" CACHE INTERNAL "The folder holding the package")
pybind11_add_module(ridersim_python MODULE NO_EXTRAS bindings.cpp run_binding.cpp study_binding.cpp tools_binding.cpp)
set_target_properties(ridersim_python PROPERTIES OUTPUT_NAME _ridersim UNITY_BUILD OFF
                      LIBRARY_OUTPUT_DIRECTORY "${RIDERSIM_PYTHON_DIR}/ridersim")
ridersim_include_root(python_root)
target_include_directories(ridersim_python PRIVATE "${python_root}")
target_link_libraries(ridersim_python PRIVATE ridersim)

# The pure-Python files are linked, not copied: an edit needs no rebuild.
file(MAKE_DIRECTORY "${RIDERSIM_PYTHON_DIR}/ridersim")
foreach(file __init__.py py.typed)
  file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/ridersim/${file}" "${RIDERSIM_PYTHON_DIR}/ridersim/${file}" SYMBOLIC)
endforeach()
