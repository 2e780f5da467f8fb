# hfvox eval against values the original HyperFun interpreter printed (README.md: provenance).
add_executable(compare_with_original compare_with_original.cpp)
target_compile_options(compare_with_original PRIVATE -Wall -Wextra)

set(ORIGINAL_DIR ${CMAKE_CURRENT_SOURCE_DIR})
function(hfvox_original_case name model object points)
  if(object STREQUAL "-")
    set(expected ${ORIGINAL_DIR}/${model}.expected)
  else()
    set(expected ${ORIGINAL_DIR}/${model}.${object}.expected)
  endif()
  add_test(NAME hfvox_original.${name}
           COMMAND compare_with_original $<TARGET_FILE:hfvox> ${ORIGINAL_DIR}/${model}.hf ${object}
                   ${ORIGINAL_DIR}/${points} ${expected})
  set_tests_properties(hfvox_original.${name} PROPERTIES LABELS cli TIMEOUT 60)
endfunction()

foreach(model language objects primitives operations convolution bezier attributes)
  hfvox_original_case(${model}_agrees_with_the_original ${model} - points_general.txt)
endforeach()
foreach(object divide root logn logd10 arcsin arccos tangent realpow zeropow index divguard)
  hfvox_original_case(errors_${object}_agree_with_the_original errors ${object} points_errors.txt)
endforeach()
