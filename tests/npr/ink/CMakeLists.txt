# Pen and ink, without POV-Ray: density jets and curvature, the visible surface's samples, widths
# in world units, silhouettes and suggestive contours, hatching, on analytic scenes traced here.
add_executable(npr_ink_tests
  density_jet_tests.cpp
  surface_sample_tests.cpp
  ink_lines_tests.cpp
  hatching_tests.cpp
  ink_pass_tests.cpp
  pass_threads_tests.cpp
  visible_surface_tests.cpp
  visible_points_tests.cpp)
target_link_libraries(npr_ink_tests PRIVATE npr GTest::gtest_main)
target_include_directories(npr_ink_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(npr_ink_tests PRIVATE -Wall -Wextra)
hfnpr_gtests(npr_ink_tests "npr.ink." npr unit)
