#pragma once
/// The console summaries of the command line: numbers as text, and what each command prints
/// from the library's result structs.
#include <cstddef>
#include <string>
#include <vector>

#include "pericontact/io/case_reader.hpp"
#include "pericontact/io/family_table.hpp"
#include "pericontact/results/solution.hpp"
#include "pericontact/study/sweep.hpp"

namespace console {

namespace pc = pericontact;

/// A number for the terminal, or `missing` where it is not finite.
std::string show(double value, const char* missing = "n/a", int digits = 6);
/// A relative difference as a signed percentage, "n/a" where it is not finite.
std::string percent(double relative);
/// The case: source, indenter, lattice, the levels' sites, material.
void print_problem(const pc::Case& input);
/// The seed's dimensionless groups (`levels`: of several levels, without the mean radius's).
void print_groups(const pc::DimensionlessGroups& g, bool levels);
/// `solve` by the localization method: one level, several levels.
void print_localization(const pc::Case& input, const pc::Solution& s);
void print_multi_level(const pc::Case& input, const pc::Solution& s);
/// `solve` by the FFT method.
void print_fft(const pc::Case& input, const pc::Solution& s);
/// Up to `count` row indices spread evenly over `size` rows, first and last included.
std::vector<std::size_t> sample_rows(std::size_t size, std::size_t count);
/// A sample of a sweep's rows (the numbers of curve.csv), the levels' radii and entry loads.
void print_sweep(const pc::Case& input, const pc::Sweep& sweep, const std::string& dir);
/// A family's table (the varied keys, each run's status and its main results; every column is
/// in DIR/family.csv).
void print_family(const pc::FamilyTable& table, const std::string& dir);

}  // namespace console
