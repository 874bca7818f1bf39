cmake_minimum_required(VERSION 3.25)
project(ridersim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Human driver on a two-wheeled self-balancing vehicle, in Simbody")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Debian's libsimbody3.7 is built without NDEBUG, and some Simbody classes change layout with it
# (SimTK::CacheEntryInfo): a translation unit compiled with -DNDEBUG segfaults in realizeTopology().
# CMake's optimised configurations add -DNDEBUG, so strip it. src/core/simbody.h also refuses NDEBUG.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()

option(RIDERSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIDERSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(RIDERSIM_FUZZ "Build the libFuzzer targets (clang only; instruments the library)" OFF)
# The Python package (src/python/) is a shared module that links every static library of the project,
# so their code must be position-independent. Not with the sanitizers: an ASan-instrumented module
# cannot be loaded into an uninstrumented Python interpreter.
if(RIDERSIM_SANITIZE OR RIDERSIM_FUZZ)
  set(python_default OFF)
else()
  set(python_default ON)
endif()
option(RIDERSIM_PYTHON "Build the Python package `ridersim` (pybind11, for /usr/bin/python3)" ${python_default})

find_package(Simbody REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
# Only OSMesa provides the gl* entry points: linking libGL as well routes them to a context-less
# libGL and every image comes out black, so OpenGL is never searched for.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Flags shared by every target of the project (not by the imported libraries).
add_library(ridersim_flags INTERFACE)
target_compile_options(ridersim_flags INTERFACE -Wall -Wextra -Wpedantic)
if(RIDERSIM_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # -fPIC alone would let every global function be interposed, which keeps the compiler from inlining
  # it within its own file; nothing here is meant to be interposed, so keep the executable's speed.
  target_compile_options(ridersim_flags INTERFACE -fno-semantic-interposition)
endif()
if(RIDERSIM_SANITIZE)
  target_compile_options(ridersim_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                  -fno-sanitize-recover=undefined)
  target_link_options(ridersim_flags INTERFACE -fsanitize=address,undefined)
endif()
if(RIDERSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RIDERSIM_FUZZ needs clang (use the `fuzz` preset)")
  endif()
  target_compile_options(ridersim_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                  -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(ridersim_flags INTERFACE -fsanitize=address,undefined)
endif()

# Data folders are found relative to the source tree unless the user says otherwise.
set(RIDERSIM_DATA_DIR "${PROJECT_SOURCE_DIR}" CACHE PATH
    "Folder that holds bodies/, motions/ and scenarios/")

add_subdirectory(src)

if(RIDERSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(RIDERSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
