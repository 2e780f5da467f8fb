# Benchmark of the stroke pass (thesis 4.4) on a 640x480 steam-like level map.
add_executable(npr_stroke_bench stroke_pass_bench.cpp)
target_link_libraries(npr_stroke_bench PRIVATE npr benchmark::benchmark)
target_include_directories(npr_stroke_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/npr/strokes)
