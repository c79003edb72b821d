# Inputs a fuzz target (fuzz/, see docs/reliability.md#fuzzing) once crashed on; each must now be
# refused as bad input: exit code 2 and no crash or sanitizer report (tests/check_exit.cmake).
# Included from tests/CMakeLists.txt. All tests here have the label `unit`.
#
#   fuzz_regressions/world/NAME.sdf       `hydrolink info` on the world
#   fuzz_regressions/mesh/NAME.sdf        `hydrolink info` on a world naming the mesh file beside it
#   fuzz_regressions/checkpoint/W_NAME.bin `hydrolink run fuzz/worlds/checkpoint_W.sdf --resume`
#                                          (W: fluid or link; the file carries that world's hash)
set(_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions)
set(_fuzz_check ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_exit.cmake)
set(_fuzz_bin $<TARGET_FILE:hydrolink>)

# In sanitizer builds, fuzz_regressions/lsan.supp leaves out a leak inside ign-common.
function(_fuzz_test name)
  add_test(NAME fuzz_regression.${name} COMMAND ${_fuzz_check} ${ARGN})
  set_tests_properties(fuzz_regression.${name} PROPERTIES LABELS unit TIMEOUT 120
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${_fuzz_dir}/lsan.supp")
endfunction()

file(GLOB _fuzz_worlds RELATIVE ${_fuzz_dir} CONFIGURE_DEPENDS
     ${_fuzz_dir}/world/*.sdf ${_fuzz_dir}/mesh/*.sdf)
foreach(file IN LISTS _fuzz_worlds)
  string(REGEX REPLACE "\\.sdf$" "" stem ${file})
  string(REPLACE "/" "." stem ${stem})
  _fuzz_test(${stem} 2 stderr "^error: " -- ${_fuzz_bin} info ${_fuzz_dir}/${file})
endforeach()

file(GLOB _fuzz_checkpoints CONFIGURE_DEPENDS ${_fuzz_dir}/checkpoint/*.bin)
foreach(file IN LISTS _fuzz_checkpoints)
  get_filename_component(stem ${file} NAME_WE)
  if(NOT stem MATCHES "^(fluid|link)_")
    message(WARNING "${file}: the name must start with fluid_ or link_ (its world)")
    continue()
  endif()
  _fuzz_test(checkpoint.${stem} 2 stderr "not a usable checkpoint" --
             ${_fuzz_bin} run ${PROJECT_SOURCE_DIR}/fuzz/worlds/checkpoint_${CMAKE_MATCH_1}.sdf
             --resume ${file} --out ${CMAKE_CURRENT_BINARY_DIR}/fuzz_regressions/${stem} --quiet)
endforeach()
