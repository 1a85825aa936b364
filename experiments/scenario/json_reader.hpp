#pragma once
// Strict, pointer-aware access to a parsed JSON document: every accessor
// knows where it is (a JSON pointer) so validation errors can say exactly
// which value is wrong, and objects reject keys nobody asked for.
#include <nlohmann/json_fwd.hpp>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/params/closest_match.hpp"

#include "experiments/scenario/input_error.hpp"

namespace sarbench {

// Reads a file and parses it; syntax errors report line and column.
nlohmann::json read_json_file(const std::string& path);
nlohmann::json parse_json_text(const std::string& text, const std::string& file);

// Escapes one reference token for a JSON pointer (RFC 6901).
std::string pointer_token(std::string_view key);

std::string join(const std::vector<std::string>& words, std::string_view sep = ", ");

class JsonReader;
// A name for results: 1-100 letters, digits, '_', '-' or '.'; fails otherwise.
std::string read_name(const JsonReader& r);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, std::string file, std::string pointer = "");

  const nlohmann::json& value() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& problem) const;

  // Object access.
  void expect_object() const;
  // Fails on any key not in `allowed`, suggesting the closest allowed one.
  void allow_keys(std::initializer_list<std::string_view> allowed) const;
  void allow_keys(const std::vector<std::string>& allowed) const;
  bool has(std::string_view key) const;
  JsonReader at(std::string_view key) const;  // fails if missing
  std::optional<JsonReader> find(std::string_view key) const;

  // Array access.
  std::size_t array_size() const;  // fails unless an array
  JsonReader at(std::size_t index) const;

  // Scalars.
  std::string as_string() const;
  double as_number() const;             // finite number
  double as_positive() const;           // finite and > 0
  std::int64_t as_integer() const;      // an integral number
  std::uint64_t as_seed() const;        // a non-negative integer
  bool as_bool() const;
  // A number or a non-empty array of numbers: one sweep axis.
  std::vector<double> as_number_list() const;
  std::vector<double> as_positive_list() const;
  std::vector<std::string> as_string_list() const;  // a string or an array of strings

  std::string type_name() const;

 private:
  const nlohmann::json* value_;
  std::string file_;
  std::string pointer_;
};

}  // namespace sarbench
