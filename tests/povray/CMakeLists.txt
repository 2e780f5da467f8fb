# Tests of the patched POV-Ray as a whole.
set(POVRAY_TEST_OUT ${CMAKE_BINARY_DIR}/tests/povray)
find_program(STOCK_POVRAY povray PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT STOCK_POVRAY)
  message(FATAL_ERROR "Debian's stock povray (/usr/bin/povray) is needed for the parity tests: install the Debian package 'povray' (./setup.sh does)")
endif()

# The series applies to a pristine copy of the source (not only to our work tree).
add_test(NAME povray.series_applies_to_pristine_source
  COMMAND ${CMAKE_SOURCE_DIR}/cmake/apply-povray-patches.sh --check
          ${HFNPR_POVRAY_PRISTINE} ${CMAKE_SOURCE_DIR}/povray-patches)
set_tests_properties(povray.series_applies_to_pristine_source PROPERTIES LABELS "povray")

# A patch that does not apply is named, with its failing hunk.
add_test(NAME povray.a_patch_that_does_not_apply_is_named_with_its_hunk
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/broken_patch_is_named.sh
          ${CMAKE_SOURCE_DIR}/cmake/apply-povray-patches.sh ${HFNPR_POVRAY_PRISTINE})
set_tests_properties(povray.a_patch_that_does_not_apply_is_named_with_its_hunk PROPERTIES LABELS "povray")

# A checksum mismatch stops the fetch with a one-line reason and leaves no tree.
add_test(NAME povray.fetch_stops_on_a_checksum_mismatch_with_one_line
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fetch_checksum_mismatch.sh
          ${CMAKE_SOURCE_DIR}/third_party/fetch-povray.sh ${HFNPR_POVRAY_DIR}/download)
set_tests_properties(povray.fetch_stops_on_a_checksum_mismatch_with_one_line PROPERTIES LABELS "povray")

add_test(NAME povray.version_banner_says_patched
  COMMAND sh -c "${HFNPR_POVRAY_BIN} --version 2>&1 | grep -q 'patched by hfnpr'")
set_tests_properties(povray.version_banner_says_patched PROPERTIES LABELS "povray")

# Stock parity: POV-Ray's own sample scenes render identically with Debian's stock binary.
set(PARITY_SCENES_DIR ${HFNPR_POVRAY_PRISTINE}/distribution/scenes)
set(PARITY_SCENES
  interior/media/media1.pov
  interior/media/media2.pov
  interior/media/hollow1.pov
  objects/blob.pov
  textures/patterns/granite.pov
  textures/patterns/densfile.pov)
foreach(scene IN LISTS PARITY_SCENES)
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME parity.stock_scene_${name}_renders_identically
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_parity.sh ${HFNPR_POVRAY_BIN} ${STOCK_POVRAY}
            $<TARGET_FILE:imgcmp> ${PARITY_SCENES_DIR}/${scene} ${POVRAY_TEST_OUT}/parity
            +W160 +H120 +A0.3)
  set_tests_properties(parity.stock_scene_${name}_renders_identically PROPERTIES LABELS "povray;parity")
endforeach()
