# npr: our renderer code, kept out of POV-Ray's files so it can be unit-tested on its own.
# The patched POV-Ray links this library (see cmake/PovRay.cmake); the headers in include/npr
# are the only thing POV-Ray's patched files include.
file(GLOB NPR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(npr STATIC ${NPR_SOURCES})
target_include_directories(npr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(npr PRIVATE glm::glm OpenVDB::openvdb)
target_compile_options(npr PRIVATE -Wall -Wextra)
