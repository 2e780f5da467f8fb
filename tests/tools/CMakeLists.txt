# Tools the tests use: image comparison with OpenImageIO.
add_executable(imgcmp imgcmp.cpp)
target_link_libraries(imgcmp PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(imgcmp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)

# Analytic test volumes written with npr's DF3 writer.
add_executable(make_volume make_volume.cpp)
target_link_libraries(make_volume PRIVATE npr)
set_target_properties(make_volume PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)

# Distinct colours of an image with their pixel counts (cartoon level areas).
add_executable(imglevels imglevels.cpp)
target_link_libraries(imglevels PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(imglevels PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)

# The dark pixels of an image (where strokes were drawn).
add_executable(imgdark imgdark.cpp)
target_link_libraries(imgdark PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(imgdark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)

# The error of a cone render's level borders against the analytic pixel coverage.
add_executable(cone_border_error cone_border_error.cpp)
target_link_libraries(cone_border_error PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(cone_border_error PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
