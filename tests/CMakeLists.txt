find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per area; each file states the physics it checks.
set(PERICONTACT_TESTS
  test_lattice
  test_indenter
  test_isolated_limit
  test_localization
  test_seed_results
  test_case_reader
  test_cli
)
foreach(name IN LISTS PERICONTACT_TESTS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pericontact::pericontact GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PERICONTACT_EXE="$<TARGET_FILE:pericontact>"
    PERICONTACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
add_dependencies(test_cli pericontact)
