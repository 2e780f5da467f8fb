# hfvox voxelize against the interpreter's pure evaluation rate, steam.hf at 200^3, same run.
add_executable(bench_voxelize voxelize_bench.cpp)
target_include_directories(bench_voxelize PRIVATE ${PROJECT_SOURCE_DIR}/hfvox/src ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(bench_voxelize PRIVATE hfvox_core npr benchmark::benchmark Threads::Threads)
target_compile_definitions(bench_voxelize PRIVATE HFVOX_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(bench_voxelize PRIVATE -Wall -Wextra)
