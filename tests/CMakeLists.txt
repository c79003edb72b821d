find_package(GTest REQUIRED)
include(GoogleTest)

# One gtest executable per test file; `label` is unit or validation.
function(hydrolink_test name label)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE hydrolink_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HYDROLINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HYDROLINK_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

include(scene.cmake)
