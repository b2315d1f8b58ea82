#pragma once
// Checks of command-line values that CLI11 does not ship: its Range and PositiveNumber let a
// NaN through (every comparison with it is false) and call a word "not in range", and no check
// of its own looks at the folder of a file to be written. A failed check makes CLI11 exit with the
// option's name and the reason. On a list option (`->delimiter(',')`) a check sees each item.
#include <CLI/CLI.hpp>

#include <climits>
#include <string>
#include <vector>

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

// The items of a comma-separated list, empty ones included ("1400,,5600" has three, "A," two).
std::vector<std::string> list_items(const std::string& text);

// A comma-separated list option whose every item passes `item` and converts to T. CLI11's own
// `->delimiter(',')` drops an empty item, so that "1400,,5600" or "A," would pass for a shorter
// list; here an empty item is refused like any other bad one, naming the option.
template <class T>
CLI::Option* add_list_option(CLI::App* app, const std::string& name, std::vector<T>& out,
                             const std::string& description, const CLI::Validator& item) {
  std::string defaults;
  for (const T& v : out) defaults += (defaults.empty() ? "" : ",") + CLI::detail::to_string(v);
  auto parse = [&out, name, item](const std::string& text) {
    std::vector<T> values;
    for (std::string piece : list_items(text)) {
      if (piece.empty()) throw CLI::ValidationError(name, "'" + text + "' has an empty item");
      const std::string problem = item(piece);
      T value{};
      if (!problem.empty()) throw CLI::ValidationError(name, problem);
      if (!CLI::detail::lexical_cast(piece, value)) throw CLI::ValidationError(name, "'" + piece + "' is not valid");
      values.push_back(value);
    }
    out = values;
  };
  return app->add_option_function<std::string>(name, parse, description)->default_str(defaults)->type_name("LIST");
}

}  // namespace cohdem::app
