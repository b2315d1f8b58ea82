#pragma once
// Checks of command-line values that CLI11 does not ship: its Range and PositiveNumber let a
// NaN through (every comparison with it is false) and call a word "not in range", and no check
// of its own looks at the folder of a file to be written. A failed check makes CLI11 exit with the
// option's name and the reason. On a list option (`->delimiter(',')`) a check sees each item.
#include <CLI/CLI.hpp>

#include <climits>

namespace cohdem::app {

// A whole number in [lo, hi].
CLI::Validator whole_in(long long lo, long long hi);

// A whole number above zero that fits an int: a count, a size.
inline CLI::Validator whole_positive() { return whole_in(1, INT_MAX); }

// A whole number from zero that fits an int: an index.
inline CLI::Validator whole_index() { return whole_in(0, INT_MAX); }

// A finite number in [lo, hi].
CLI::Validator finite_in(double lo, double hi);

// A finite number above zero.
CLI::Validator finite_positive();

// A file to be written: not a folder, in a folder that exists.
CLI::Validator file_to_write();

// A folder to be written into: one that exists, or a path where nothing is yet (the command
// makes it).
CLI::Validator folder_to_write();

}  // namespace cohdem::app
