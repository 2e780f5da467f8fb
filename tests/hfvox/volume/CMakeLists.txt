# Unit tests of hfvox's volume layer: sample grids, the voxelizer, the .inc, VDB and slice files.
file(GLOB HFVOX_VOLUME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# fuzz/random_program.cpp: the random programs the adaptive voxelizer is compared on.
add_executable(hfvox_volume_tests ${HFVOX_VOLUME_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/fuzz/random_program.cpp)
target_include_directories(hfvox_volume_tests PRIVATE ${PROJECT_SOURCE_DIR}/hfvox/src ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(hfvox_volume_tests PRIVATE hfvox_core npr OpenVDB::openvdb OpenImageIO::OpenImageIO
  GTest::gtest_main)
target_compile_definitions(hfvox_volume_tests PRIVATE HFVOX_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(hfvox_volume_tests PRIVATE -Wall -Wextra)
hfnpr_gtests(hfvox_volume_tests "" unit volume)
