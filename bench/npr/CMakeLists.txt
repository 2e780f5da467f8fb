# Rays per second of npr's threshold crossings: exact vs sampled N on a 200^3 turbulent volume.
add_executable(npr_crossing_bench crossing_bench.cpp)
target_link_libraries(npr_crossing_bench PRIVATE npr benchmark::benchmark)
