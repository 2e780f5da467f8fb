# The patched POV-Ray: fetched by third_party/fetch-povray.sh, patched with povray-patches/series
# and built by POV-Ray's own autotools in ${CMAKE_BINARY_DIR}/povray (see cmake/build-povray.sh).
# The target always runs; POV-Ray's make then rebuilds only what changed. It links npr, and
# hfvox_core for `density { hyperfun ... }` (a static archive: only the objects used).
set(HFNPR_POVRAY_DIR ${CMAKE_BINARY_DIR}/povray)
add_custom_target(povray ALL
  COMMAND ${CMAKE_SOURCE_DIR}/cmake/build-povray.sh
          ${CMAKE_SOURCE_DIR} ${HFNPR_POVRAY_DIR}
          "$<TARGET_FILE:hfvox_core> $<TARGET_FILE:npr> ${SLEEF_LIBRARY}"
          "${CMAKE_SOURCE_DIR}/npr/include ${CMAKE_SOURCE_DIR}/hfvox/include" ${CMAKE_BINARY_DIR}/bin
  BYPRODUCTS ${CMAKE_BINARY_DIR}/bin/povray
  COMMENT "Patching and building POV-Ray 3.7.0.10"
  USES_TERMINAL VERBATIM)
add_dependencies(povray npr hfvox_core)
set(HFNPR_POVRAY_BIN ${CMAKE_BINARY_DIR}/bin/povray)
set(HFNPR_POVRAY_PRISTINE ${HFNPR_POVRAY_DIR}/pristine)
