#include "casefile/detail/table_reader.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "casefile/case_error.hpp"
#include "core/units.hpp"

namespace pkm::casefile {

std::string describe(const toml::node& n) {
  std::ostringstream os;
  if (const auto* s = n.as_string()) {
    os << '"' << s->get() << '"';
  } else if (n.is_table()) {
    os << "a table";
  } else {
    n.visit([&os](const auto& v) { os << v; });
  }
  std::string out = os.str();
  if (out.size() > 60) out = out.substr(0, 57) + "...";
  return out;
}

namespace {
const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}
}  // namespace

TableReader::TableReader(const toml::table& table, std::string file, std::string section)
    : table_(&table), file_(std::move(file)), section_(std::move(section)) {}

bool TableReader::has(std::string_view key) const {
  return table_->contains(key);
}

std::vector<std::string> TableReader::keys() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : *table_) out.emplace_back(k.str());
  std::sort(out.begin(), out.end(), [this](const std::string& x, const std::string& y) {
    return table_->get(x)->source().begin < table_->get(y)->source().begin;
  });
  return out;
}

std::string TableReader::where(std::string_view key) const {
  std::string loc = file_;
  const toml::node* n = table_->get(key);
  const auto line = n != nullptr ? n->source().begin.line : table_->source().begin.line;
  if (line > 0) {
    loc += fmt::format(":{}", line);
  } else if (n != nullptr) {
    loc += " (--set)";
  }
  return section_.empty() ? fmt::format("{}: {}", loc, key) : fmt::format("{}: [{}] {}", loc, section_, key);
}

const toml::node* TableReader::node(std::string_view key) {
  const toml::node* n = table_->get(key);
  if (n != nullptr) used_.emplace(key);
  return n;
}

void TableReader::type_error(std::string_view key, const toml::node& n, std::string_view expected) const {
  // A table has no short value to show: its type says it all.
  if (n.is_table()) throw CaseError(fmt::format("{}: expected {}, got a table", where(key), expected));
  throw CaseError(fmt::format("{}: expected {}, got {} {}", where(key), expected, type_name(n), describe(n)));
}

std::optional<double> TableReader::optional_number(std::string_view key) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  double v = 0.0;
  if (const auto* f = n->as_floating_point()) {
    v = f->get();
  } else if (const auto* i = n->as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    type_error(key, *n, "a number");
  }
  if (!std::isfinite(v)) throw CaseError(fmt::format("{}: must be finite, got {}", where(key), v));
  return v;
}

double TableReader::number(std::string_view key) {
  auto v = optional_number(key);
  if (!v) throw CaseError(fmt::format("{}: missing required key", where(key)));
  return *v;
}

std::optional<double> TableReader::number_or_word(std::string_view key, std::string_view word) {
  const toml::node* n = table_->get(key);
  if (n == nullptr) throw CaseError(fmt::format("{}: missing required key", where(key)));
  if (const auto* s = n->as_string()) {
    used_.emplace(key);
    if (s->get() == word) return std::nullopt;
    type_error(key, *n, fmt::format("a number or \"{}\"", word));
  }
  if (!n->is_number()) {
    used_.emplace(key);
    type_error(key, *n, fmt::format("a number or \"{}\"", word));
  }
  return number(key);
}

double TableReader::angle_deg(std::string_view key) {
  return core::deg_to_rad(number(key));
}

std::optional<std::int64_t> TableReader::optional_integer(std::string_view key, std::int64_t min, std::int64_t max) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const auto* i = n->as_integer();
  if (i == nullptr) type_error(key, *n, "an integer");
  const std::int64_t v = i->get();
  if (v < min || v > max) {
    throw CaseError(fmt::format("{}: value {} out of range [{}, {}]", where(key), v, min, max));
  }
  return v;
}

std::int64_t TableReader::integer(std::string_view key, std::int64_t min, std::int64_t max) {
  auto v = optional_integer(key, min, max);
  if (!v) throw CaseError(fmt::format("{}: missing required key", where(key)));
  return *v;
}

std::optional<std::string> TableReader::optional_string(std::string_view key, const std::vector<std::string>& allowed) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const auto* s = n->as_string();
  if (s == nullptr) type_error(key, *n, "a string");
  std::string v = s->get();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
    throw CaseError(fmt::format("{}: value \"{}\" is not one of: {}", where(key), v, fmt::join(allowed, ", ")));
  }
  return v;
}

std::string TableReader::string(std::string_view key, const std::vector<std::string>& allowed) {
  auto v = optional_string(key, allowed);
  if (!v) throw CaseError(fmt::format("{}: missing required key", where(key)));
  return *v;
}

std::optional<bool> TableReader::optional_bool(std::string_view key) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const auto* b = n->as_boolean();
  if (b == nullptr) type_error(key, *n, "true or false");
  return b->get();
}

std::optional<std::vector<double>> TableReader::optional_numbers(std::string_view key, std::size_t count) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const auto* arr = n->as_array();
  if (arr == nullptr || arr->size() != count) type_error(key, *n, fmt::format("an array of {} numbers", count));
  std::vector<double> out;
  for (const auto& e : *arr) {
    if (const auto* f = e.as_floating_point()) {
      out.push_back(f->get());
    } else if (const auto* i = e.as_integer()) {
      out.push_back(static_cast<double>(i->get()));
    } else {
      type_error(key, *n, fmt::format("an array of {} numbers", count));
    }
  }
  return out;
}

std::vector<double> TableReader::numbers(std::string_view key, std::size_t count) {
  auto v = optional_numbers(key, count);
  if (!v) throw CaseError(fmt::format("{}: missing required key", where(key)));
  return *v;
}

std::optional<TableReader> TableReader::table(std::string_view key) {
  const toml::node* n = node(key);
  if (n == nullptr) return std::nullopt;
  const auto* t = n->as_table();
  if (t == nullptr) type_error(key, *n, "a table");
  return TableReader(*t, file_, section_.empty() ? std::string(key) : section_ + "." + std::string(key));
}

void TableReader::require_range(std::string_view key, double value, double lo, double hi, std::string_view unit) const {
  if (!(value >= lo && value <= hi)) {
    throw CaseError(fmt::format("{}: value {} {} out of range [{}, {}] {}", where(key), value, unit, lo, hi, unit));
  }
}

void TableReader::finish() const {
  std::vector<std::string> unknown;
  for (const auto& [k, v] : *table_) {
    if (!used_.contains(k.str())) unknown.push_back(where(k.str()));
  }
  if (!unknown.empty()) {
    throw CaseError(fmt::format("unknown key{}: {}", unknown.size() > 1 ? "s" : "", fmt::join(unknown, "; ")));
  }
}

}  // namespace pkm::casefile
