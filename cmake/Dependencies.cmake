# Every dependency is a Debian package; setup.sh installs them. A missing one stops the
# configure step with the name of the package to install.

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

macro(hfnpr_require found debian_package what)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: install the Debian package '${debian_package}' (./setup.sh does)")
  endif()
endmacro()

# Through pkg-config: Debian's OpenImageIO CMake config names OpenCV include paths that only
# exist with libopencv-dev installed, which we do not need.
pkg_check_modules(OIIO QUIET IMPORTED_TARGET OpenImageIO)
hfnpr_require(OIIO_FOUND libopenimageio-dev "OpenImageIO")
add_library(OpenImageIO::OpenImageIO ALIAS PkgConfig::OIIO)

find_package(glm CONFIG QUIET)
hfnpr_require(glm_FOUND libglm-dev "GLM")

find_package(GTest CONFIG QUIET)
hfnpr_require(GTest_FOUND libgtest-dev "GoogleTest")

find_package(benchmark CONFIG QUIET)
hfnpr_require(benchmark_FOUND libbenchmark-dev "Google Benchmark")

find_path(SLEEF_INCLUDE_DIR sleef.h)
find_library(SLEEF_LIBRARY sleef)
if(SLEEF_INCLUDE_DIR AND SLEEF_LIBRARY)
  set(SLEEF_FOUND TRUE)
endif()
hfnpr_require(SLEEF_FOUND libsleef-dev "SLEEF (vector math)")
add_library(hfnpr::sleef UNKNOWN IMPORTED)
set_target_properties(hfnpr::sleef PROPERTIES IMPORTED_LOCATION ${SLEEF_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${SLEEF_INCLUDE_DIR})

# OpenVDB ships a FindOpenVDB.cmake module in Debian's package.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB /usr/lib/cmake/OpenVDB)
find_package(OpenVDB QUIET)
hfnpr_require(OpenVDB_FOUND libopenvdb-dev "OpenVDB")
