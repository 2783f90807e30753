cmake_minimum_required(VERSION 3.20)
project(pericontact VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Periodic contact of indenter arrays with an elastic half-space")

option(PERICONTACT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PERICONTACT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(PERICONTACT_BUILD_PYTHON "Build the Python module (pybind11, Debian's python3)" ON)
option(PERICONTACT_SANITIZE "Build everything with AddressSanitizer and UBSan" OFF)
option(PERICONTACT_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (Clang; sanitizers on)" OFF)

if(PERICONTACT_SANITIZE OR PERICONTACT_BUILD_FUZZERS)
  # Every unit instrumented; undefined behaviour stops the program (a test or fuzz run fails).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PERICONTACT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PERICONTACT_BUILD_FUZZERS needs Clang (libFuzzer): "
                        "-DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# FFTW3 (Debian's libfftw3-dev ships no CMake package): the double-precision library and its
# OpenMP threads, which share the OpenMP runtime of the solver's own loops.
find_path(FFTW3_INCLUDE_DIR fftw3.h REQUIRED)
find_library(FFTW3_LIBRARY fftw3 REQUIRED)
find_library(FFTW3_OMP_LIBRARY fftw3_omp REQUIRED)

configure_file(include/pericontact/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/pericontact/version.hpp @ONLY)

add_library(pericontact_lib
  src/error.cpp
  src/resources.cpp
  src/geometry/lattice.cpp
  src/geometry/indenter.cpp
  src/geometry/material.cpp
  src/geometry/coating.cpp
  src/geometry/friction.cpp
  src/geometry/independent_asperities.cpp
  src/geometry/load.cpp
  src/geometry/problem.cpp
  src/geometry/periodic_grid.cpp
  src/geometry/surface.cpp
  src/geometry/rough_surface.cpp
  src/numerics/quadrature.cpp
  src/numerics/roots.cpp
  src/localization/spot_pressure.cpp
  src/localization/spot_discretisation.cpp
  src/localization/localization_solver.cpp
  src/localization/multi_level_solver.cpp
  src/numerics/fftw_planner.cpp
  src/fft/fft_solver.cpp
  src/fft/spots.cpp
  src/fft/periodic_method.cpp
  src/stress/stress_tensor.cpp
  src/stress/periodic_stress.cpp
  src/stress/localization_stress.cpp
  src/stress/stress_field.cpp
  src/results/solution.cpp
  src/study/solve.cpp
  src/study/compare.cpp
  src/study/design.cpp
  src/study/entry_loads.cpp
  src/study/sweep.cpp
  src/study/stress_report.cpp
  src/io/case_reader.cpp
  src/io/case_family.cpp
  src/io/family_table.cpp
  src/io/case_design.cpp
  src/io/writers.cpp
  src/io/output_folder.cpp
  src/io/field_io.cpp
  src/io/height_map_reader.cpp
  src/io/numeric_table.cpp
)
add_library(pericontact::pericontact ALIAS pericontact_lib)
# Position-independent, so that the library links into shared objects (the Python module).
set_target_properties(pericontact_lib PROPERTIES OUTPUT_NAME pericontact POSITION_INDEPENDENT_CODE ON)
target_include_directories(pericontact_lib PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(pericontact_lib
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE Eigen3::Eigen tomlplusplus::tomlplusplus OpenMP::OpenMP_CXX
          ${FFTW3_OMP_LIBRARY} ${FFTW3_LIBRARY})
target_include_directories(pericontact_lib PRIVATE ${FFTW3_INCLUDE_DIR})
target_compile_options(pericontact_lib PRIVATE -Wall -Wextra -Wpedantic)
# The dense systems of the localization method are small (tens to a few hundred unknowns):
# Eigen's own threads only cost time there (and must be off in every unit, one template
# instance serves them all).
target_compile_definitions(pericontact_lib PRIVATE EIGEN_DONT_PARALLELIZE)
# Position-independent code may not inline a function of the library into another (a shared
# object's symbols can be interposed at load time); the library's own calls are never meant to
# be interposed, and the stress quadratures lose 5 % without their inlined helpers.
target_compile_options(pericontact_lib PRIVATE
                       $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)
# The stress quadratures' inner loops take square roots of sums of squares (never negative):
# without errno handling they vectorise.
set_source_files_properties(src/stress/localization_stress.cpp PROPERTIES COMPILE_OPTIONS
                            -fno-math-errno)

add_executable(pericontact apps/pericontact.cpp apps/console.cpp)
target_link_libraries(pericontact PRIVATE pericontact::pericontact CLI11::CLI11)
target_compile_options(pericontact PRIVATE -Wall -Wextra)
# The executable lands at build/pericontact.
set_target_properties(pericontact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The library used directly (README, "Library"); the test suite runs it.
add_executable(pericontact_library_example examples/library/seed_fig4.cpp)
target_link_libraries(pericontact_library_example PRIVATE pericontact::pericontact)

if(PERICONTACT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(PERICONTACT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(PERICONTACT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PERICONTACT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(GNUInstallDirs)
install(TARGETS pericontact pericontact_lib EXPORT pericontactTargets
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/pericontact DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/pericontact/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pericontact)
install(EXPORT pericontactTargets NAMESPACE pericontact::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pericontact)

message(STATUS "pericontact ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}, "
               "tests ${PERICONTACT_BUILD_TESTS}, benchmarks ${PERICONTACT_BUILD_BENCHMARKS}, "
               "python ${PERICONTACT_BUILD_PYTHON}")
