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

# Brush image files (through the OpenImageIO module): their own executable, as it links
# OpenImageIO to write its test images and so loads slowly.
add_executable(npr_brush_file_tests brush_file_tests.cpp)
target_link_libraries(npr_brush_file_tests PRIVATE npr OpenImageIO::OpenImageIO GTest::gtest_main)
target_compile_options(npr_brush_file_tests PRIVATE -Wall -Wextra)
add_dependencies(npr_brush_file_tests npr_images)
hfnpr_gtests(npr_brush_file_tests "npr.strokes." npr unit)
