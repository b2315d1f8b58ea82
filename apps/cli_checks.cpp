#include "cli_checks.hpp"

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <optional>

namespace cohdem::app {
namespace {

// The finite number `text` spells, if it spells one.
std::optional<double> finite_number(const std::string& text) {
  double value = 0;
  if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value)) return std::nullopt;
  return value;
}

}  // namespace

std::vector<std::string> list_items(const std::string& text) {
  std::vector<std::string> items(1);
  for (char c : text) {
    if (c == ',')
      items.emplace_back();
    else
      items.back() += c;
  }
  return items;
}

CLI::Validator whole_in(long long lo, long long hi) {
  return CLI::Validator(
      [=](std::string& text) {
        long long value = 0;
        if (CLI::detail::lexical_cast(text, value) && value >= lo && value <= hi) return std::string();
        return fmt::format("'{}' is not a whole number in [{}, {}]", text, lo, hi);
      },
      fmt::format("[{} - {}]", lo, hi));
}

CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [=](std::string& text) {
        const std::optional<double> v = finite_number(text);
        if (v && *v >= lo && *v <= hi) return std::string();
        return fmt::format("'{}' is not a finite number in [{}, {}]", text, lo, hi);
      },
      fmt::format("[{} - {}]", lo, hi));
}

CLI::Validator finite_positive() {
  return CLI::Validator(
      [](std::string& text) {
        const std::optional<double> v = finite_number(text);
        if (v && *v > 0) return std::string();
        return fmt::format("'{}' is not a finite number above zero", text);
      },
      "POSITIVE");
}

CLI::Validator file_to_write() {
  return CLI::Validator(
      [](std::string& text) {
        if (text.empty()) return std::string("an empty file name");
        const std::filesystem::path path(text);
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) return fmt::format("'{}' is a folder, not a file", text);
        const std::filesystem::path folder = path.parent_path();
        if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
          return fmt::format("no folder '{}' to write '{}' into", folder.string(), text);
        return std::string();
      },
      "FILE");
}

CLI::Validator folder_to_write() {
  return CLI::Validator(
      [](std::string& text) {
        if (text.empty()) return std::string("an empty folder name");
        const std::filesystem::path path(text);
        std::error_code ec;  // a name too long or unreadable: output_folder_problem says it
        if (std::filesystem::exists(path, ec) && !std::filesystem::is_directory(path, ec))
          return fmt::format("'{}' is a file, not a folder", text);
        return std::string();
      },
      "DIR");
}

}  // namespace cohdem::app
