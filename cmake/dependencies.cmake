# Every third-party dependency is found here, once, so a missing package fails at
# configure time with a message naming the Debian package that provides it.

macro(guardspeed_require found pkg what)
  if(NOT ${found})
    message(FATAL_ERROR "guardspeed: ${what} not found; install the Debian package '${pkg}' "
                        "(or run: bash .ci/setup)")
  endif()
endmacro()

find_package(Threads REQUIRED)
find_package(CGAL QUIET)
guardspeed_require(CGAL_FOUND libcgal-dev "CGAL")
find_package(Eigen3 3.3 QUIET NO_MODULE)
guardspeed_require(Eigen3_FOUND libeigen3-dev "Eigen3")
find_package(nlohmann_json 3.10 QUIET)
guardspeed_require(nlohmann_json_FOUND nlohmann-json3-dev "nlohmann_json")
find_package(CLI11 QUIET)
guardspeed_require(CLI11_FOUND libcli11-dev "CLI11")
find_package(LibLZMA QUIET)
guardspeed_require(LIBLZMA_FOUND liblzma-dev "liblzma (for .graphml.xz)")
# Debian ships two configs named NLopt (C and C++); NLopt::nlopt_cxx lives in cmake/nlopt_cxx.
find_path(GUARDSPEED_NLOPT_CXX_DIR NLoptConfig.cmake
          PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx /usr/lib/cmake/nlopt_cxx
                /usr/local/lib/cmake/nlopt_cxx)
if(GUARDSPEED_NLOPT_CXX_DIR)
  find_package(NLopt CONFIG QUIET PATHS ${GUARDSPEED_NLOPT_CXX_DIR} NO_DEFAULT_PATH)
endif()
if(NOT TARGET NLopt::nlopt_cxx)
  set(NLopt_FOUND FALSE)
endif()
guardspeed_require(NLopt_FOUND libnlopt-cxx-dev "NLopt (C++ config, target NLopt::nlopt_cxx)")
find_package(ompl QUIET)
guardspeed_require(OMPL_FOUND libompl-dev "OMPL")
find_package(PkgConfig QUIET)
guardspeed_require(PKG_CONFIG_FOUND pkg-config "pkg-config")
# Ipopt 3.11 ships no CMake config; its pkg-config flags carry -DHAVE_CSTDDEF.
pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
guardspeed_require(IPOPT_FOUND coinor-libipopt-dev "Ipopt")
# COIN-OR CBC solves the static cover's integer programs (src/cover/set_cover.cpp).
pkg_check_modules(CBC QUIET IMPORTED_TARGET cbc)
guardspeed_require(CBC_FOUND coinor-libcbc-dev "COIN-OR CBC")

if(GUARDSPEED_BUILD_TESTS)
  find_package(GTest QUIET)
  guardspeed_require(GTest_FOUND libgtest-dev "GoogleTest")
endif()
if(GUARDSPEED_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  guardspeed_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")
endif()

if(GUARDSPEED_BUILD_PYTHON)
  # The system interpreter (Debian's python3-dev), not one that happens to be first on PATH.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module)
  guardspeed_require(Python3_FOUND python3-dev "Python 3 (interpreter and headers)")
  find_package(pybind11 2.6 CONFIG QUIET)
  guardspeed_require(pybind11_FOUND pybind11-dev "pybind11")
endif()

# OMPL 1.5 exports variables, not targets: wrap them in one imported target.
if(NOT TARGET guardspeed_ompl)
  add_library(guardspeed_ompl INTERFACE)
  target_include_directories(guardspeed_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(guardspeed_ompl INTERFACE ${OMPL_LIBRARIES})
endif()

# expat parses GraphML (a real XML parser: CDATA, references, namespaces).
find_package(EXPAT QUIET)
guardspeed_require(EXPAT_FOUND libexpat1-dev "expat")

# GMP's C++ interface (gmpxx) holds the exact coordinates in plain stage data.
find_library(GMPXX_LIBRARY gmpxx)
guardspeed_require(GMPXX_LIBRARY libgmp-dev "gmpxx")

# GDAL/OGR (optional, libgdal-dev): GeoPackage, Shapefile, FlatGeobuf, KML, GML and DXF floor plans
# in, --gpkg out. Found and used by default; without it those formats are refused in one line.
option(GUARDSPEED_WITH_GDAL "Read and write GIS formats through GDAL (libgdal-dev)" ON)
set(GUARDSPEED_HAVE_GDAL OFF)
if(GUARDSPEED_WITH_GDAL)
  find_package(GDAL CONFIG QUIET)
  if(GDAL_FOUND)
    set(GUARDSPEED_HAVE_GDAL ON)
    message(STATUS "guardspeed: GDAL ${GDAL_VERSION} found: GIS formats in, --gpkg out")
  else()
    message(STATUS "guardspeed: GDAL not found (Debian: libgdal-dev): GeoPackage, Shapefile, FlatGeobuf, KML, "
                   "GML and DXF input and --gpkg output are off")
  endif()
endif()
