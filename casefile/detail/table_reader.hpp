#pragma once
// Validated, unit-converting reads from one TOML table. Every key read is marked used;
// finish() rejects the keys nobody read. Errors name file:line, [section] key and value.
#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/units.hpp"

namespace pkm::casefile {

class TableReader {
 public:
  /// `section` is the dotted path of the table ("" for the root), for messages.
  TableReader(const toml::table& table, std::string file, std::string section);

  [[nodiscard]] bool has(std::string_view key) const;
  /// The table's keys, in the file's order (for tables whose keys are names, not fields).
  [[nodiscard]] std::vector<std::string> keys() const;

  /// Required number (integers accepted). Units are the caller's: the key names them.
  [[nodiscard]] double number(std::string_view key);
  [[nodiscard]] std::optional<double> optional_number(std::string_view key);
  /// A number, or the string `word` (returns nullopt for the word).
  [[nodiscard]] std::optional<double> number_or_word(std::string_view key, std::string_view word);
  /// Lengths given in mm (key ends in _mm), returned in metres.
  [[nodiscard]] double length_mm(std::string_view key) { return core::mm_to_m(number(key)); }
  /// Angles given in degrees (key ends in _deg), returned in radians.
  [[nodiscard]] double angle_deg(std::string_view key);
  [[nodiscard]] std::int64_t integer(std::string_view key, std::int64_t min, std::int64_t max);
  [[nodiscard]] std::optional<std::int64_t> optional_integer(std::string_view key, std::int64_t min, std::int64_t max);
  [[nodiscard]] std::string string(std::string_view key, const std::vector<std::string>& allowed = {});
  [[nodiscard]] std::optional<std::string> optional_string(std::string_view key,
                                                           const std::vector<std::string>& allowed = {});
  [[nodiscard]] std::optional<bool> optional_bool(std::string_view key);
  /// An array of exactly n numbers.
  [[nodiscard]] std::vector<double> numbers(std::string_view key, std::size_t n);
  [[nodiscard]] std::optional<std::vector<double>> optional_numbers(std::string_view key, std::size_t n);
  /// A sub-table; nullopt when absent.
  [[nodiscard]] std::optional<TableReader> table(std::string_view key);

  /// Throws CaseError if value lies outside [lo, hi] (inclusive), naming key and range.
  void require_range(std::string_view key, double value, double lo, double hi, std::string_view unit) const;

  /// "file:line: [section] key" for a key of this table (line omitted when not from a file).
  [[nodiscard]] std::string where(std::string_view key) const;
  /// Throws CaseError listing every key of this table that was never read.
  void finish() const;

  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  [[nodiscard]] const toml::node* node(std::string_view key);
  [[noreturn]] void type_error(std::string_view key, const toml::node& n, std::string_view expected) const;
  const toml::table* table_;
  std::string file_;
  std::string section_;
  std::set<std::string, std::less<>> used_;
};

/// A short rendering of a TOML value for messages ("5", "\"abc\"", "[1, 2]").
[[nodiscard]] std::string describe(const toml::node& n);

}  // namespace pkm::casefile
