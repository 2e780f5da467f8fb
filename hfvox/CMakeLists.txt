# hfvox: the HyperFun interpreter as a library (front end, compiler, tape evaluator, standard
# library) and the hfvox command-line tool, a thin front end over it.

# Sources are listed by folder so that each layer stays on its own.
file(GLOB HFVOX_LIB_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lib/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/front/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/compile/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/eval/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/volume/*.cpp)

add_library(hfvox_core STATIC ${HFVOX_LIB_SOURCES})
target_include_directories(hfvox_core
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hfvox_core PUBLIC Threads::Threads PRIVATE hfnpr::sleef)
target_compile_options(hfvox_core PRIVATE -Wall -Wextra)

file(GLOB HFVOX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(hfvox ${HFVOX_CLI_SOURCES})
target_include_directories(hfvox PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hfvox PRIVATE hfvox_core npr OpenImageIO::OpenImageIO)
target_compile_definitions(hfvox PRIVATE HFVOX_VERSION="${PROJECT_VERSION}")
target_compile_options(hfvox PRIVATE -Wall -Wextra)
