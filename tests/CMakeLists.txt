# One GoogleTest executable per *_test.cc, named after the file; each test case is its own CTest
# test (discovered when ctest runs, so the build does not execute anything).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)

foreach(source ${test_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ROBOCERT_LIBRARIES} GTest::gtest GTest::gmock GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  add_dependencies(${name} robocert)  # CLI-level tests run the real executable
  target_compile_definitions(${name} PRIVATE
    ROBOCERT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ROBOCERT_CLI="$<TARGET_FILE:robocert>")
  # The bounds cache of every test lives in the build tree, never in the user's home.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                       PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache"
                       TIMEOUT 600)  # a hang fails its test instead of stalling the whole run
endforeach()

# Extra per-test needs (the KDL oracle, CLI checks) live next to the tests that need them.
file(GLOB_RECURSE extra CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(file ${extra})
  include(${file})
endforeach()
