find_package(benchmark REQUIRED)
add_executable(bench_localization bench_localization.cpp)
target_link_libraries(bench_localization PRIVATE pericontact::pericontact benchmark::benchmark)

# Prints the self-convergence table of docs/validation.md.
add_executable(convergence_table convergence_table.cpp)
target_link_libraries(convergence_table PRIVATE pericontact::pericontact)

# Timing of the FFT solver: transform pair, time per CG iteration, the seed's cases.
add_executable(bench_fft bench_fft.cpp)
target_link_libraries(bench_fft PRIVATE pericontact::pericontact benchmark::benchmark)

# Prints the FFT solver's convergence table on Hertz's problem (docs/validation.md).
add_executable(fft_convergence fft_convergence.cpp)
target_link_libraries(fft_convergence PRIVATE pericontact::pericontact)

add_executable(bench_stress bench_stress.cpp)
target_link_libraries(bench_stress PRIVATE pericontact::pericontact benchmark::benchmark
                      OpenMP::OpenMP_CXX)

# Prints the comparison of the two methods (docs/validation.md).
add_executable(method_agreement method_agreement.cpp)
target_link_libraries(method_agreement PRIVATE pericontact::pericontact)

# Prints the stress tables of docs/validation.md (two methods; blend widths).
add_executable(stress_agreement stress_agreement.cpp)
target_link_libraries(stress_agreement PRIVATE pericontact::pericontact)

# Prints the time of one FFT pair on a grid: the unit of the time-to-solution measures.
add_executable(fft_pair_time fft_pair_time.cpp)
target_include_directories(fft_pair_time PRIVATE ${FFTW3_INCLUDE_DIR})
target_link_libraries(fft_pair_time PRIVATE ${FFTW3_OMP_LIBRARY} ${FFTW3_LIBRARY} OpenMP::OpenMP_CXX)

# Prints the accuracy of the FFT method's defaults against extrapolated references
# (docs/validation.md).
add_executable(default_accuracy default_accuracy.cpp)
target_link_libraries(default_accuracy PRIVATE pericontact::pericontact)

# Prints the sub-pixel area tables of docs/validation.md.
add_executable(area_convergence area_convergence.cpp)
target_link_libraries(area_convergence PRIVATE pericontact::pericontact)
