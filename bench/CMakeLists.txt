find_package(benchmark REQUIRED)
add_executable(bench_localization bench_localization.cpp)
target_link_libraries(bench_localization PRIVATE pericontact::pericontact benchmark::benchmark)
