#include "experiments/scenario/json_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace sarbench {

using nlohmann::json;

namespace {

std::string line_column(const std::string& text, std::size_t offset) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

bool find_pointer(const json& v, const std::string& needle, std::string& pointer) {
  if (v.is_string()) return v.get<std::string>() == needle;
  if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      std::string sub;
      if (find_pointer(it.value(), needle, sub)) {
        pointer = "/" + pointer_token(it.key()) + sub;
        return true;
      }
    }
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      std::string sub;
      if (find_pointer(v[i], needle, sub)) {
        pointer = "/" + std::to_string(i) + sub;
        return true;
      }
    }
  }
  return false;
}

// A number too large for a double (1e400) is valid JSON but not a finite
// value. Find where it is: swap the literal for a marker string, parse
// again and search for the marker's JSON pointer.
[[noreturn]] void report_overflow(const std::string& text, const std::string& file, const std::string& what) {
  const auto q1 = what.find('\''), q2 = what.rfind('\'');
  const std::string literal = q1 != std::string::npos && q2 > q1 ? what.substr(q1 + 1, q2 - q1 - 1) : "";
  const std::size_t at = literal.empty() ? std::string::npos : text.find(literal);
  if (at == std::string::npos) throw InputError(file, "", "number out of range: not a finite number");
  const std::string marker = "\x01sarbench-non-finite";
  std::string patched = text;
  patched.replace(at, literal.size(), json(marker).dump());
  std::string pointer;
  try {
    find_pointer(json::parse(patched), marker, pointer);
  } catch (const json::exception&) {
    pointer.clear();
  }
  throw InputError(file, pointer, "expected a finite number, got " + literal + " (" + line_column(text, at) + ")");
}

}  // namespace

json parse_json_text(const std::string& text, const std::string& file) {
  try {
    return json::parse(text);
  } catch (const json::out_of_range& e) {
    report_overflow(text, file, e.what());
  } catch (const json::parse_error& e) {
    // Translate the byte offset into a line and column people can find.
    const std::size_t end = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    std::string what = e.what();
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error ..."
    const auto pos = what.find("syntax error");
    const std::string detail = pos == std::string::npos ? what : what.substr(pos);
    throw InputError(file, "", "malformed JSON at " + line_column(text, end) + ": " + detail);
  }
}

json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", std::string("cannot read file: ") + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "cannot read file");
  return parse_json_text(ss.str(), path);
}

std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string join(const std::vector<std::string>& words, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) out += sep;
    out += words[i];
  }
  return out;
}

JsonReader::JsonReader(const json& value, std::string file, std::string pointer)
    : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {}

void JsonReader::fail(const std::string& problem) const {
  throw InputError(file_, pointer_.empty() ? "/" : pointer_, problem);
}

std::string JsonReader::type_name() const {
  if (value_->is_number()) return "a number";
  if (value_->is_string()) return "a string";
  if (value_->is_boolean()) return "a boolean";
  if (value_->is_null()) return "null";
  if (value_->is_array()) return "an array";
  return "an object";
}

void JsonReader::expect_object() const {
  if (!value_->is_object()) fail("expected an object, got " + type_name());
}

void JsonReader::allow_keys(std::initializer_list<std::string_view> allowed) const {
  std::vector<std::string> v;
  for (auto k : allowed) v.emplace_back(k);
  allow_keys(v);
}

void JsonReader::allow_keys(const std::vector<std::string>& allowed) const {
  expect_object();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
    const std::string hint = closest_match(it.key(), allowed);
    JsonReader child(it.value(), file_, pointer_ + "/" + pointer_token(it.key()));
    child.fail("unknown key \"" + it.key() + "\"" +
               (hint.empty() ? "; allowed keys: " + join(allowed) : "; did you mean \"" + hint + "\"?"));
  }
}

bool JsonReader::has(std::string_view key) const {
  return value_->is_object() && value_->contains(std::string(key));
}

JsonReader JsonReader::at(std::string_view key) const {
  expect_object();
  auto it = value_->find(std::string(key));
  if (it == value_->end()) fail("missing required key \"" + std::string(key) + "\"");
  return JsonReader(*it, file_, pointer_ + "/" + pointer_token(key));
}

std::optional<JsonReader> JsonReader::find(std::string_view key) const {
  expect_object();
  auto it = value_->find(std::string(key));
  if (it == value_->end()) return std::nullopt;
  return JsonReader(*it, file_, pointer_ + "/" + pointer_token(key));
}

std::size_t JsonReader::array_size() const {
  if (!value_->is_array()) fail("expected an array, got " + type_name());
  return value_->size();
}

JsonReader JsonReader::at(std::size_t index) const {
  return JsonReader((*value_)[index], file_, pointer_ + "/" + std::to_string(index));
}

std::string JsonReader::as_string() const {
  if (!value_->is_string()) fail("expected a string, got " + type_name());
  return value_->get<std::string>();
}

double JsonReader::as_number() const {
  if (!value_->is_number()) fail("expected a number, got " + type_name());
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonReader::as_positive() const {
  const double v = as_number();
  if (!(v > 0.0)) {
    std::ostringstream s;
    s << "must be greater than 0, got " << v;
    fail(s.str());
  }
  return v;
}

std::int64_t JsonReader::as_integer() const {
  if (value_->is_number_integer()) return value_->get<std::int64_t>();
  const double v = as_number();
  if (std::floor(v) != v || std::fabs(v) > 9.0e15) fail("expected an integer");
  return static_cast<std::int64_t>(v);
}

std::uint64_t JsonReader::as_seed() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  const std::int64_t v = as_integer();
  if (v < 0) fail("expected a non-negative integer, got " + std::to_string(v));
  return static_cast<std::uint64_t>(v);
}

bool JsonReader::as_bool() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + type_name());
  return value_->get<bool>();
}

namespace {
// A number or a non-empty array of numbers, each element read by `one` so
// that an error names the element's own pointer.
template <class ReadOne>
std::vector<double> read_list(const JsonReader& r, ReadOne one) {
  if (!r.value().is_array()) {
    if (!r.value().is_number()) r.fail("expected a number or a list of numbers, got " + r.type_name());
    return {one(r)};
  }
  if (r.value().empty()) r.fail("expected a number or a non-empty list of numbers, got an empty list");
  std::vector<double> out;
  for (std::size_t i = 0; i < r.value().size(); ++i) out.push_back(one(r.at(i)));
  return out;
}
}  // namespace

std::vector<double> JsonReader::as_number_list() const {
  return read_list(*this, [](const JsonReader& e) { return e.as_number(); });
}

std::vector<double> JsonReader::as_positive_list() const {
  return read_list(*this, [](const JsonReader& e) { return e.as_positive(); });
}

std::vector<std::string> JsonReader::as_string_list() const {
  if (value_->is_string()) return {as_string()};
  std::vector<std::string> out;
  const std::size_t n = array_size();
  for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).as_string());
  return out;
}

std::string read_name(const JsonReader& r) {
  const std::string s = r.as_string();
  const bool ok = !s.empty() && s.size() <= 100 && s != "." && s != ".." &&
                  std::all_of(s.begin(), s.end(), [](unsigned char c) {
                    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
                  });
  if (!ok) r.fail("invalid name \"" + s + "\": use 1-100 letters, digits, '_', '-' or '.'");
  return s;
}

}  // namespace sarbench
