# libFuzzer targets, built with -DHYDROLINK_FUZZ=ON (see the top-level CMakeLists.txt and the
# README's "Fuzzing"): fuzz_world (scene::load_world), fuzz_checkpoint (driver::load_checkpoint),
# fuzz_mesh (scene::read_mesh_file). `cmake --build DIR --target fuzz` builds all three.
add_custom_target(fuzz)
foreach(name world checkpoint mesh)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE hydrolink_core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE HYDROLINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(fuzz fuzz_${name})
endforeach()
