# Unit tests of the HyperFun standard and attribute library (hfvox/src/lib), through its
# registry: every test looks its function up with find_function(), as the interpreter does.
file(GLOB HFVOX_LIB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hfvox_lib_tests ${HFVOX_LIB_TEST_SOURCES})
target_include_directories(hfvox_lib_tests PRIVATE ${PROJECT_SOURCE_DIR}/hfvox/src)
target_link_libraries(hfvox_lib_tests PRIVATE hfvox_core GTest::gtest_main)
target_compile_options(hfvox_lib_tests PRIVATE -Wall -Wextra)
hfnpr_gtests(hfvox_lib_tests "hfvox.lib." unit)

# Speed of the functions the steam model spends its time in (not a test: run it by hand,
# build/bin/hfvox_lib_benchmark).
add_executable(hfvox_lib_benchmark ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/lib_benchmark.cpp)
target_include_directories(hfvox_lib_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/hfvox/src)
target_link_libraries(hfvox_lib_benchmark PRIVATE hfvox_core benchmark::benchmark_main)
