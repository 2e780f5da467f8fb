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
# Slice images go through OpenImageIO, whose ~260 shared libraries take longer to load than a
# 200^3 voxelize: they live in a module that hfvox loads only for `slice` and `stack`
# (src/volume/slice_image_io.h).
add_library(hfvox_images MODULE src/volume/images/slice_image_io.cpp src/volume/atomic_output.cpp)
target_include_directories(hfvox_images PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hfvox_images PRIVATE npr OpenImageIO::OpenImageIO)
set_target_properties(hfvox_images PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(hfvox_core PRIVATE HFVOX_IMAGES_MODULE_PATH="$<TARGET_FILE:hfvox_images>")
add_dependencies(hfvox_core hfvox_images)
# OpenVDB alike: linking libopenvdb costs every process about 70 ms of symbol relocation at start,
# more than a 200^3 voxelize of the steam; only the commands that read or write VDB files load
# this module (src/volume/vdb_backend.h).
add_library(hfvox_vdb MODULE src/volume/vdb/openvdb_io.cpp src/volume/atomic_output.cpp)
target_include_directories(hfvox_vdb PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hfvox_vdb PRIVATE npr OpenVDB::openvdb)
set_target_properties(hfvox_vdb PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_compile_definitions(hfvox_core PRIVATE HFVOX_VDB_MODULE_PATH="$<TARGET_FILE:hfvox_vdb>")
add_dependencies(hfvox_core hfvox_vdb)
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
