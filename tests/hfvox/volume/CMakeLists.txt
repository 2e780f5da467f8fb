# Unit tests of hfvox's volume layer: sample grids, the voxelizer, the .inc, VDB and slice files.
file(GLOB HFVOX_VOLUME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hfvox_volume_tests ${HFVOX_VOLUME_TEST_SOURCES})
target_include_directories(hfvox_volume_tests PRIVATE ${PROJECT_SOURCE_DIR}/hfvox/src)
target_link_libraries(hfvox_volume_tests PRIVATE hfvox_core npr OpenVDB::openvdb OpenImageIO::OpenImageIO
  GTest::gtest_main)
target_compile_definitions(hfvox_volume_tests PRIVATE HFVOX_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(hfvox_volume_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(hfvox_volume_tests DISCOVERY_TIMEOUT 60 TEST_LIST hfvox_volume_unit_tests)
# Two labels: gtest_discover_tests flattens a list given in PROPERTIES, so they are set from an
# include file that CTest reads after the discovered tests (which define the TEST_LIST variable).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/volume_labels.cmake
  "set_tests_properties(\${hfvox_volume_unit_tests} PROPERTIES LABELS \"unit;volume\")\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/volume_labels.cmake)
