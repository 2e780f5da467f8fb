# Tools the tests use: image comparison with OpenImageIO.
add_executable(imgcmp imgcmp.cpp)
target_link_libraries(imgcmp PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(imgcmp PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bin)
