find_package(GTest REQUIRED)
include(GoogleTest)

# Debian's interpreter, which has python3-numpy and python3-vtk9 (tests that read files back).
set(PERICONTACT_PYTHON "/usr/bin/python3" CACHE FILEPATH "Python with numpy and vtk for tests")

# One executable per area; each file states the physics it checks.
set(PERICONTACT_TESTS
  test_lattice
  test_indenter
  test_isolated_limit
  test_localization
  test_seed_results
  test_case_reader
  test_cli
  test_fft_solver
  test_field_io
  test_fft_cli
  test_method_agreement
  test_stress
  test_localization_stress
  test_stress_cli
  test_problem
  test_multi_level
  test_multi_level_cli
  test_studies
  test_hardening_cli
  test_hostile_input_cli
  test_case_family
  test_level_attribution
  test_map_reports_cli
  test_design
  test_friction
  test_coating
  test_coating_cli
)
foreach(name IN LISTS PERICONTACT_TESTS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pericontact::pericontact GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PERICONTACT_EXE="$<TARGET_FILE:pericontact>"
    PERICONTACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PERICONTACT_PYTHON="${PERICONTACT_PYTHON}")
  # ctest -j runs suites side by side on few cores: OpenMP threads must sleep, not spin, while
  # they wait, or two processes' spinning threads slow each other down many times over.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
endforeach()
add_dependencies(test_cli pericontact)
add_dependencies(test_fft_cli pericontact)
add_dependencies(test_stress_cli pericontact)
add_dependencies(test_multi_level_cli pericontact)
add_dependencies(test_hardening_cli pericontact)
add_dependencies(test_hostile_input_cli pericontact)
add_dependencies(test_map_reports_cli pericontact)

# The library example of the README runs and prints the seed's Fig. 4 value.
add_test(NAME LibraryExample.SeedFig4 COMMAND pericontact_library_example)
set_tests_properties(LibraryExample.SeedFig4 PROPERTIES PASS_REGULAR_EXPRESSION
                     "a/l: localization 0.45[0-9]+, exact 0.45" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# The Python suite (tests/python): the module against the command line and the seed's figures.
# One ctest entry per file, so that ctest -j runs them side by side.
if(PERICONTACT_BUILD_PYTHON)
  foreach(suite IN ITEMS test_api test_cli_set test_plot test_figures test_design)
    add_test(NAME python.${suite}
             COMMAND ${PERICONTACT_PYTHON} -m pytest -q -p no:cacheprovider
                     ${PROJECT_SOURCE_DIR}/tests/python/${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PERICONTACT_EXE=$<TARGET_FILE:pericontact>;OMP_WAIT_POLICY=PASSIVE;MPLBACKEND=Agg")
  endforeach()
  # Every command the README and docs show runs as written (tests/docs_commands.py).
  add_test(NAME docs.commands
           COMMAND ${PERICONTACT_PYTHON} ${PROJECT_SOURCE_DIR}/tests/docs_commands.py
                   ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  set_tests_properties(docs.commands PROPERTIES TIMEOUT 900)
  # The notebook-style example runs and finds the seed's Fig. 5 behaviour.
  add_test(NAME python.example_fig5_family
           COMMAND ${PERICONTACT_PYTHON} ${PROJECT_SOURCE_DIR}/examples/python/fig5_family.py)
  set_tests_properties(python.example_fig5_family PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;OMP_WAIT_POLICY=PASSIVE"
    PASS_REGULAR_EXPRESSION "l' = 0.5 +a' from 0.0[0-9]+ to 0.2[0-9]+")
endif()
