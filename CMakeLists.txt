cmake_minimum_required(VERSION 3.20)
project(guardspeed VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(GUARDSPEED_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GUARDSPEED_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(GUARDSPEED_BUILD_PYTHON "Build the Python module (pybind11)" ON)

# Polygon instances used by tests and benchmarks: the repository's own copy (tests/data/polygons,
# origins and licences in its SOURCES.md); point elsewhere for a larger set.
set(GUARDSPEED_DATA_DIR "${CMAKE_SOURCE_DIR}/tests/data/polygons"
    CACHE PATH "Directory holding the polygon instances for tests and benchmarks")

# Sanitizers (CI runs the whole test suite this way): address + undefined behaviour.
option(GUARDSPEED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(GUARDSPEED_SANITIZE)
  # vptr is off: CGAL's arrangements (the tests' independent kernel check) downcast their list
  # nodes in a way the vptr check reports, though it is the intended layout.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# libFuzzer targets (clang): every library instrumented for coverage and the sanitizers.
option(GUARDSPEED_BUILD_FUZZ "Build the libFuzzer targets under fuzz/ (clang only)" OFF)
if(GUARDSPEED_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "guardspeed: GUARDSPEED_BUILD_FUZZ needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Static stage libraries go into one shared library (guardspeed::guardspeed) as well.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

include(cmake/dependencies.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)

add_subdirectory(src)
add_subdirectory(roadmap)
add_subdirectory(solvers)

include(cmake/install.cmake)

if(GUARDSPEED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GUARDSPEED_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(GUARDSPEED_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
