# libFuzzer targets: the case reader, the --set families, the height-map readers (.npy, CSV) and the profile table.
# scripts/fuzz.sh builds and runs them for a bounded time against the seed corpus in corpus/.
foreach(target IN ITEMS fuzz_case_reader fuzz_case_family fuzz_height_map fuzz_profile_table)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE pericontact::pericontact)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
