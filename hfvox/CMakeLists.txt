# hfvox: the HyperFun interpreter as a library (front end, compiler, tape evaluator, standard
# library) and the hfvox command-line tool, a thin front end over it.

# Sources are listed by folder so that each layer stays on its own.
file(GLOB HFVOX_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/interval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lib/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lib/interval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/front/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/tape/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/compile/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/eval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/model/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/volume/*.cpp)

add_library(hfvox_core STATIC ${HFVOX_LIB_SOURCES})
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # g++ compiles this one file for AVX2 through its "#pragma GCC target"; clang has no such
  # pragma and passes __m256d arguments in registers only when the file is built for AVX2.
  set_source_files_properties(src/lib/cauchy_segments_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/lib/cauchy_points_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-mavx512dq;-mavx512vl;-mavx2;-mfma")
  set_source_files_properties(src/lib/noise_avx512.cpp PROPERTIES COMPILE_OPTIONS
    "-mavx512f;-mavx512dq;-mavx512vl;-mavx2;-mfma;-ffp-contract=off")
else()
  # The AVX-512 noise repeats the scalar code's arithmetic step by step: no fused multiply-adds.
  set_source_files_properties(src/lib/noise_avx512.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
target_include_directories(hfvox_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hfvox_core PUBLIC Threads::Threads npr ${CMAKE_DL_LIBS} PRIVATE hfnpr::sleef)
# A module that hfvox_core loads on first use (src/volume/module_loader.h), built into bin/ beside
# the executable; DEFINE names the macro that gives the loader the build tree's copy.
function(hfvox_module target define)
  cmake_parse_arguments(M "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${target} MODULE ${M_SOURCES})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE npr ${M_LIBS})
  set_target_properties(${target} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_compile_definitions(hfvox_core PRIVATE ${define}="$<TARGET_FILE:${target}>")
  add_dependencies(hfvox_core ${target})
endfunction()
# Slice images go through OpenImageIO, whose ~260 shared libraries take longer to load than a
# 200^3 voxelize: hfvox loads them only for `slice` and `stack` (src/volume/slice_image_io.h).
hfvox_module(hfvox_images HFVOX_IMAGES_MODULE_PATH
  SOURCES src/volume/images/slice_image_io.cpp src/volume/atomic_output.cpp LIBS OpenImageIO::OpenImageIO)
# OpenVDB alike: linking libopenvdb costs every process about 70 ms of symbol relocation at start,
# more than a 200^3 voxelize of the steam; only the commands that read or write VDB files load
# it (src/volume/vdb_backend.h).
hfvox_module(hfvox_vdb HFVOX_VDB_MODULE_PATH
  SOURCES src/volume/vdb/openvdb_io.cpp src/volume/atomic_output.cpp LIBS OpenVDB::openvdb)
target_compile_options(hfvox_core PRIVATE -Wall -Wextra)

file(GLOB HFVOX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(hfvox ${HFVOX_CLI_SOURCES})
target_include_directories(hfvox PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hfvox PRIVATE hfvox_core npr)
target_compile_definitions(hfvox PRIVATE HFVOX_VERSION="${PROJECT_VERSION}")
target_compile_options(hfvox PRIVATE -Wall -Wextra)
# npr links OpenVDB for the renderer's VDB reader, which hfvox does not use: without
# --as-needed the executable would still load libopenvdb at start.
target_link_options(hfvox PRIVATE "LINKER:--as-needed")
