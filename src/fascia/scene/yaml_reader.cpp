/// @file
/// Checked access to YAML nodes for the scene loader.

#include "fascia/scene/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "fascia/scene/scene_loader.hpp"

namespace fascia::scene_detail {

namespace {

/// "a.b" from "a" and "b"; just "b" at the top level.
std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

/// "a, b or c".
std::string join_alternatives(std::initializer_list<std::string_view> names,
                              std::string_view last_word) {
  std::string out;
  std::size_t i = 0;
  for (std::string_view name : names) {
    if (i > 0 && i + 1 == names.size()) {
      out.append(" ").append(last_word).append(" ");
    } else if (i > 0) {
      out.append(", ");
    }
    out.append(name);
    ++i;
  }
  return out;
}

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

/// True for the YAML spellings of infinity and not-a-number.
bool is_yaml_non_finite(const std::string& text) {
  const std::string t = lowercase(text);
  return t == ".nan" || t == ".inf" || t == "+.inf" || t == "-.inf" || t == "nan" ||
         t == "inf" || t == "+inf" || t == "-inf" || t == "infinity" || t == "-infinity";
}

/// Result of reading a decimal number.
enum class Parsed { Ok, NotANumber, OutOfRange };

/// Parses the whole of `text` as a double.
Parsed parse_double_checked(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return Parsed::NotANumber;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ptr != end) return Parsed::NotANumber;
  if (ec == std::errc::result_out_of_range) return Parsed::OutOfRange;
  return ec == std::errc() ? Parsed::Ok : Parsed::NotANumber;
}

/// Parses the whole of `text` as a double; false if it is not a number or out of range.
bool parse_double(std::string_view text, double& value) {
  return parse_double_checked(text, value) == Parsed::Ok;
}

/// Parses the whole of `text` as a decimal integer.
bool parse_integer(std::string_view text, long long& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

/// Text of a bound for messages ("0.5", "-1").
std::string format_bound(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

// --- YamlValue ------------------------------------------------------------------------------

YamlValue::YamlValue(YAML::Node node, std::string path, const std::string* file,
                     int fallback_line)
    : node_(std::move(node)), path_(std::move(path)), file_(file), line_(line_of(node_)) {
  // An empty value has no text of its own: yaml-cpp marks it where the next token starts.
  if (line_ == 0 || node_.IsNull()) line_ = fallback_line;
}

void YamlValue::fail(const std::string& what) const { throw_scene_error(where(), what); }

std::string YamlValue::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a sequence";
  if (node_.Tag() == "!") return "the string \"" + node_.Scalar() + "\"";
  return "'" + node_.Scalar() + "'";
}

double YamlValue::number() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe());
  const std::string& text = node_.Scalar();
  if (node_.Tag() == "!") fail("expected a number, got " + describe());
  if (is_yaml_non_finite(text)) fail("must be a finite number, got " + text);
  double value = 0.0;
  const Parsed parsed = parse_double_checked(text, value);
  if (parsed == Parsed::NotANumber) fail("expected a number, got " + describe());
  if (parsed == Parsed::OutOfRange) fail("out of the range of double precision, got " + text);
  if (!std::isfinite(value)) fail("must be a finite number, got " + text);
  return value;
}

double YamlValue::number_above(double lo) const {
  const double x = number();
  if (!(x > lo)) fail("must be > " + format_bound(lo) + ", got " + node_.Scalar());
  return x;
}

double YamlValue::number_at_least(double lo) const {
  const double x = number();
  if (!(x >= lo)) fail("must be >= " + format_bound(lo) + ", got " + node_.Scalar());
  return x;
}

double YamlValue::number_between(double lo, double hi) const {
  const double x = number();
  if (!(x > lo && x < hi)) {
    fail("must lie in (" + format_bound(lo) + ", " + format_bound(hi) + "), got " +
         node_.Scalar());
  }
  return x;
}

int YamlValue::integer() const {
  if (!node_.IsScalar() || node_.Tag() == "!") fail("expected an integer, got " + describe());
  const std::string& text = node_.Scalar();
  long long value = 0;
  if (!parse_integer(text, value)) {
    double as_double = 0.0;
    if (parse_double(text, as_double) || is_yaml_non_finite(text)) {
      fail("must be an integer, got " + text);
    }
    fail("expected an integer, got " + describe());
  }
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    fail("integer out of range, got " + text);
  }
  return static_cast<int>(value);
}

int YamlValue::integer_at_least(int lo) const {
  const int n = integer();
  if (n < lo) fail("must be >= " + std::to_string(lo) + ", got " + std::to_string(n));
  return n;
}

std::string YamlValue::string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe());
  return node_.Scalar();
}

std::string YamlValue::choice(std::initializer_list<std::string_view> accepted) const {
  if (!node_.IsScalar()) {
    fail("expected one of " + join_alternatives(accepted, "or") + ", got " + describe());
  }
  const std::string text = node_.Scalar();
  for (std::string_view option : accepted) {
    if (text == option) return text;
  }
  fail("unknown value '" + text + "' (accepted: " + join_alternatives(accepted, "or") + ")");
}

Vec3 YamlValue::vec3() const {
  if (!node_.IsSequence() || node_.size() != 3) {
    const std::string got = node_.IsSequence()
                                ? "a sequence of " + std::to_string(node_.size())
                                : describe();
    fail("expected 3 numbers [x, y, z], got " + got);
  }
  const std::vector<YamlValue> parts = items();
  return Vec3(parts[0].number(), parts[1].number(), parts[2].number());
}

std::vector<YamlValue> YamlValue::items(bool null_is_empty) const {
  if (null_is_empty && node_.IsNull()) return {};
  if (!node_.IsSequence()) fail("expected a sequence, got " + describe());
  std::vector<YamlValue> out;
  out.reserve(node_.size());
  std::size_t i = 0;
  for (const YAML::Node& item : node_) {  // iterated: indexed access is not O(1) in every yaml-cpp
    out.emplace_back(item, path_ + "[" + std::to_string(i) + "]", file_, line_);
    ++i;
  }
  return out;
}

KeyReader YamlValue::map(std::initializer_list<std::string_view> accepted) const {
  return KeyReader(*this, node_, accepted, file_);
}

// --- KeyReader ------------------------------------------------------------------------------

KeyReader::KeyReader(const YamlValue& self, const YAML::Node& node,
                     std::initializer_list<std::string_view> accepted, const std::string* file)
    : self_(self), file_(file) {
  if (!node.IsMap()) self_.fail("expected a map, got " + self_.describe());
  for (const auto& kv : node) {
    const int line = line_of(kv.first) > 0 ? line_of(kv.first) : self_.line();
    if (!kv.first.IsScalar()) {
      throw_scene_error(SourceLocation{*file_, line, self_.path()}, "keys must be plain names");
    }
    const std::string key = kv.first.Scalar();
    const SourceLocation at{*file_, line, child_path(self_.path(), key)};
    if (find(key) != nullptr) {
      throw_scene_error(at, "duplicate key (first given on line " +
                                std::to_string(find(key)->key_line) + ")");
    }
    if (std::find(accepted.begin(), accepted.end(), key) == accepted.end()) {
      throw_scene_error(at, "unknown key '" + key + "' (accepted: " +
                                join_alternatives(accepted, "and") + ")");
    }
    entries_.push_back(Entry{key, line, kv.second});
  }
}

const KeyReader::Entry* KeyReader::find(std::string_view key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

YamlValue KeyReader::value_of(const Entry& entry) const {
  return YamlValue(entry.value, child_path(self_.path(), entry.key), file_, entry.key_line);
}

YamlValue KeyReader::at(std::string_view key) const {
  const Entry* e = find(key);
  if (e == nullptr) self_.fail("missing required key '" + std::string(key) + "'");
  return value_of(*e);
}

std::optional<YamlValue> KeyReader::get(std::string_view key) const {
  const Entry* e = find(key);
  if (e == nullptr) return std::nullopt;
  return value_of(*e);
}

int KeyReader::key_line(std::string_view key) const {
  const Entry* e = find(key);
  return e != nullptr ? e->key_line : self_.line();
}

double KeyReader::number_or(std::string_view key, double fallback) const {
  const auto v = get(key);
  return v ? v->number() : fallback;
}

int KeyReader::integer_at_least_or(std::string_view key, int lo, int fallback) const {
  const auto v = get(key);
  return v ? v->integer_at_least(lo) : fallback;
}

std::string KeyReader::choice_or(std::string_view key,
                                 std::initializer_list<std::string_view> accepted,
                                 std::string fallback) const {
  const auto v = get(key);
  return v ? v->choice(accepted) : fallback;
}

std::string KeyReader::at_most_one_of(std::initializer_list<std::string_view> keys) const {
  std::vector<const Entry*> present;
  for (std::string_view key : keys) {
    if (const Entry* e = find(key)) present.push_back(e);
  }
  if (present.empty()) return "";
  if (present.size() > 1) {
    std::sort(present.begin(), present.end(),
              [](const Entry* a, const Entry* b) { return a->key_line < b->key_line; });
    const Entry& first = *present.front();
    const Entry& second = *present[1];
    throw_scene_error(
        SourceLocation{*file_, second.key_line, child_path(self_.path(), second.key)},
        "give only one of " + join_alternatives(keys, "or") + " ('" + first.key +
            "' is also given)");
  }
  return present.front()->key;
}

std::string KeyReader::exactly_one_of(std::initializer_list<std::string_view> keys) const {
  const std::string key = at_most_one_of(keys);
  if (key.empty()) self_.fail("give one of " + join_alternatives(keys, "or"));
  return key;
}

void KeyReader::forbid(std::string_view key, const std::string& why) const {
  if (const auto v = get(key)) {
    throw_scene_error(SourceLocation{*file_, key_line(key), v->path()}, why);
  }
}

}  // namespace fascia::scene_detail
