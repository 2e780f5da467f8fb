include(GoogleTest)

# Unit tests of each library, then the end-to-end tests that need the built tools.
# Labels: unit (library tests), cli (hfvox command line), povray (patched renderer),
# parity (stock behaviour kept), image (golden images), animation (frames, time series).
add_subdirectory(tools)
add_subdirectory(hfvox)
add_subdirectory(npr)
add_subdirectory(cli)
if(HFNPR_BUILD_POVRAY)
  add_subdirectory(povray)
  add_subdirectory(animation)
endif()
add_subdirectory(stability)
add_subdirectory(bad)
add_subdirectory(robustness)
