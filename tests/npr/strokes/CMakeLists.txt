# Unit tests of npr's stroke method (thesis 4.4), on level maps built by hand.
add_executable(npr_stroke_tests
  stroke_outline_tests.cpp
  stroke_appearance_tests.cpp
  stroke_keep_tests.cpp
  stroke_style_tests.cpp
  stroke_brush_tests.cpp)
target_link_libraries(npr_stroke_tests PRIVATE npr GTest::gtest_main)
target_include_directories(npr_stroke_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(npr_stroke_tests PRIVATE -Wall -Wextra)
hfnpr_gtests(npr_stroke_tests "npr.strokes." npr unit)
