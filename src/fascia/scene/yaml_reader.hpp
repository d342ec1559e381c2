#pragma once
/// @file
/// Checked access to a parsed YAML document (private to the scene loader).
///
/// A `YamlValue` is a node together with its key path ("bodies[0].material.poisson") and the file
/// it came from; every accessor either returns a value of the requested type or throws a
/// SceneError "file:line: key.path: what is wrong". A `KeyReader` reads a map whose keys are
/// checked against an accepted list (unknown and duplicate keys are errors).

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "fascia/math/types.hpp"
#include "fascia/scene/scene_spec.hpp"

namespace fascia::scene_detail {

class KeyReader;

/// A YAML node with the key path and file that locate it.
class YamlValue {
 public:
  /// `fallback_line` (1-based) is used when the node carries no position (a null value).
  YamlValue(YAML::Node node, std::string path, const std::string* file, int fallback_line);

  const std::string& path() const { return path_; }
  /// 1-based line of the value.
  int line() const { return line_; }
  SourceLocation where() const { return SourceLocation{*file_, line_, path_}; }
  [[noreturn]] void fail(const std::string& what) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_null() const { return node_.IsNull(); }
  bool is_scalar() const { return node_.IsScalar(); }

  /// A finite number (a plain YAML scalar; quoted strings, .nan and .inf are errors).
  double number() const;
  /// A number with `lo < x`.
  double number_above(double lo) const;
  /// A number with `lo <= x`.
  double number_at_least(double lo) const;
  /// A number in the open interval (lo, hi).
  double number_between(double lo, double hi) const;
  /// An integer (2.5 or "2" are errors).
  int integer() const;
  /// An integer >= lo.
  int integer_at_least(int lo) const;
  /// Any scalar, as written.
  std::string string() const;
  /// A scalar among `accepted`; the error lists them.
  std::string choice(std::initializer_list<std::string_view> accepted) const;
  /// A sequence of exactly three numbers.
  Vec3 vec3() const;
  /// The elements of a sequence (a null value counts as empty when `null_is_empty`).
  std::vector<YamlValue> items(bool null_is_empty = false) const;
  /// This value as a map with the given accepted keys.
  KeyReader map(std::initializer_list<std::string_view> accepted) const;

  /// What the value is, for messages: "a map", "a sequence", "nothing", "'abc'".
  std::string describe() const;

 private:
  YAML::Node node_;
  std::string path_;
  const std::string* file_;
  int line_;
};

/// A YAML map whose keys have been checked against an accepted list.
class KeyReader {
 public:
  KeyReader(const YamlValue& self, const YAML::Node& node,
            std::initializer_list<std::string_view> accepted, const std::string* file);

  const YamlValue& self() const { return self_; }
  bool has(std::string_view key) const { return find(key) != nullptr; }
  /// A required key's value (missing: an error at the map).
  YamlValue at(std::string_view key) const;
  /// An optional key's value.
  std::optional<YamlValue> get(std::string_view key) const;
  /// 1-based line of a present key.
  int key_line(std::string_view key) const;

  double number_or(std::string_view key, double fallback) const;
  int integer_at_least_or(std::string_view key, int lo, int fallback) const;
  std::string choice_or(std::string_view key, std::initializer_list<std::string_view> accepted,
                        std::string fallback) const;

  /// Exactly one of `keys` must be present; returns it. Names the offending keys otherwise.
  std::string exactly_one_of(std::initializer_list<std::string_view> keys) const;
  /// At most one of `keys`; returns it, or "" when none is present.
  std::string at_most_one_of(std::initializer_list<std::string_view> keys) const;
  /// A present `key` is an error with `why` (e.g. "only used with shape_function: shepard").
  void forbid(std::string_view key, const std::string& why) const;

 private:
  struct Entry {
    std::string key;
    int key_line;
    YAML::Node value;
  };
  const Entry* find(std::string_view key) const;
  YamlValue value_of(const Entry& entry) const;

  YamlValue self_;
  const std::string* file_;
  std::vector<Entry> entries_;
};

/// 1-based line of a node's mark, or 0 when it has none.
int line_of(const YAML::Node& node);

}  // namespace fascia::scene_detail
