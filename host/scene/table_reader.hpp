#pragma once
// Reading one table of a scene with toml++: unknown keys refused up front, each value
// type-checked and range-checked as it is read, every failure a SceneError naming the scene, the
// key, its value and what is allowed. Used by scene.cpp only, which holds the rules themselves.
#include <fmt/format.h>

#include <toml++/toml.h>
#include <climits>
#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "host/scene/scene.hpp"

namespace cohdem::scene_detail {

// Dimensional values are 0 (where allowed) or of a magnitude in [1e-100, 1e100]: the products of
// a few of them (areas, masses, stiffness ratios, time scales) then stay finite and non-zero.
constexpr double kMaxMagnitude = 1e100;

inline const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date/time";
  }
}

// Reads the keys of one table: rejects unknown keys up front, then type-checks each read.
class TableReader {
 public:
  TableReader(const std::string& source, std::string name, const toml::table* table,
              std::initializer_list<const char*> allowed)
      : source_(source), name_(std::move(name)), table_(table) {
    if (!table_) return;
    std::string list;
    for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
    for (auto&& [key, node] : *table_) {
      bool known = false;
      for (const char* k : allowed) known = known || key.str() == k;
      if (!known) fail(fmt::format("unknown key '{}.{}' (allowed in [{}]: {})", name_, key.str(), name_, list));
    }
  }

  bool has(const char* key) const { return table_ && table_->contains(key); }

  // Integers are accepted where floats are expected; non-finite values never are.
  bool number(const char* key, double& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    if (const auto* i = n->as_integer()) {
      out = static_cast<double>(i->get());
    } else if (const auto* f = n->as_floating_point()) {
      out = f->get();
      if (!std::isfinite(out)) fail(fmt::format("{} = {} must be a finite number", full(key), out));
    } else {
      fail(fmt::format("{} must be a number, got {}", full(key), type_name(*n)));
    }
    return true;
  }

  bool integer(const char* key, long long& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    const auto* i = n->as_integer();
    if (!i) fail(fmt::format("{} must be an integer, got {}", full(key), type_name(*n)));
    out = i->get();
    return true;
  }

  bool string(const char* key, std::string& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    const auto* s = n->as_string();
    if (!s) fail(fmt::format("{} must be a string, got {}", full(key), type_name(*n)));
    out = s->get();
    return true;
  }

  // A number or an array of numbers.
  bool numbers(const char* key, std::vector<double>& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    out.clear();
    const toml::array* a = n->as_array();
    if (!a) fail(fmt::format("{} must be an array of numbers, got {}", full(key), type_name(*n)));
    for (const toml::node& e : *a) {
      if (const auto* i = e.as_integer())
        out.push_back(double(i->get()));
      else if (const auto* f = e.as_floating_point(); f && std::isfinite(f->get()))
        out.push_back(f->get());
      else
        fail(fmt::format("{} must be an array of finite numbers, got an element that is {}", full(key), type_name(e)));
    }
    return true;
  }

  // A string or an array of strings.
  bool strings(const char* key, std::vector<std::string>& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    out.clear();
    if (const auto* s = n->as_string()) {
      out.push_back(s->get());
      return true;
    }
    const toml::array* a = n->as_array();
    if (!a) fail(fmt::format("{} must be a string or an array of strings, got {}", full(key), type_name(*n)));
    for (const toml::node& e : *a) {
      const auto* s = e.as_string();
      if (!s) fail(fmt::format("{} must be an array of strings, got an element that is {}", full(key), type_name(e)));
      out.push_back(s->get());
    }
    if (out.empty()) fail(fmt::format("{} = [] is out of range: allowed at least one sample type", full(key)));
    return true;
  }

  bool boolean(const char* key, bool& out) const {
    const toml::node* n = find(key);
    if (!n) return false;
    const auto* b = n->as_boolean();
    if (!b) fail(fmt::format("{} must be a boolean (true or false), got {}", full(key), type_name(*n)));
    out = b->get();
    return true;
  }

  std::string full(const char* key) const { return name_ + "." + key; }

  [[noreturn]] void fail(const std::string& what) const {
    throw SceneError(fmt::format("scene {}: {}", source_, what));
  }

  // "<key> = <value> is out of range: allowed <range>[: <why>]" unless ok.
  template <class T>
  void require(bool ok, const char* key, T value, const std::string& range, const std::string& why = "") const {
    if (ok) return;
    fail(fmt::format("{} = {} is out of range: allowed {}{}", full(key), value, range, why.empty() ? "" : ": " + why));
  }

  // Reads and range-checks an int-sized integer in [lo, hi].
  void count(const char* key, int& out, long long lo, long long hi = INT_MAX) const {
    long long v = out;
    if (!integer(key, v)) return;
    require(v >= lo && v <= hi, key, v, fmt::format("[{}, {}]", lo, hi));
    out = static_cast<int>(v);
  }

  void positive(const char* key, double& out) const {
    if (number(key, out)) require(out > 0, key, out, "(0, inf)");
  }
  void non_negative(const char* key, double& out) const {
    if (number(key, out)) require(out >= 0, key, out, "[0, inf)");
  }
  // A dimensional value: a magnitude in [1e-100, 1e100], or 0 where zero_allowed.
  void magnitude(const char* key, double& out, bool zero_allowed) const {
    if (!number(key, out)) return;
    const bool ok = (zero_allowed && out == 0) || (out >= 1 / kMaxMagnitude && out <= kMaxMagnitude);
    require(ok, key, out, zero_allowed ? "0 or [1e-100, 1e+100]" : "[1e-100, 1e+100]",
            "a dimensional value, of a magnitude whose products with the others stay finite");
  }

 private:
  const toml::node* find(const char* key) const { return table_ ? table_->get(key) : nullptr; }

  const std::string& source_;
  std::string name_;
  const toml::table* table_;
};

// One choice among fixed words, e.g. on_failure = "stop" | "continue".
inline void choose(const TableReader& r, const char* key, std::string& out, std::initializer_list<const char*> words) {
  if (!r.string(key, out)) return;
  std::string list;
  for (const char* w : words) {
    if (out == w) return;
    list += (list.empty() ? "" : " | ") + fmt::format("\"{}\"", w);
  }
  r.fail(fmt::format("{} = \"{}\" is not allowed: allowed {}", r.full(key), out, list));
}

inline const toml::table* sub_table(const toml::table& root, const std::string& source, const char* name) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (!n->is_table())
    throw SceneError(fmt::format("scene {}: '{}' must be a table [{}], got {}", source, name, name, type_name(*n)));
  return n->as_table();
}

}  // namespace cohdem::scene_detail
