# The interpreter on the thesis's steam model: ns per voxel on a 200³ grid, one and two threads,
# against a hand-written C++ version of the same model compiled with the same flags.
add_executable(bench_interp steam_bench.cpp)
target_include_directories(bench_interp PRIVATE ${PROJECT_SOURCE_DIR}/hfvox/src ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(bench_interp PRIVATE hfvox_core benchmark::benchmark Threads::Threads)
target_compile_definitions(bench_interp PRIVATE HFVOX_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(bench_interp PRIVATE -Wall -Wextra)
