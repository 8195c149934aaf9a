// The checked YAML reader under the scenario loader: typed values with ranges, unknown and
// duplicate keys refused with "did you mean", and every error pointing at file:line: key. The
// scenario's schema (which keys, which ranges) is in loader.cpp; this file knows no key.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "engine/types.h"
#include "scenarios/loader.h"

namespace swarm3d::scenarios::yaml_reader {

using engine::Vec3;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// The "line" of an error in a value that came from --set.
constexpr char kSetLine[] = "<--set>";

/// A number as a person would write it (6 significant digits).
std::string Short(double v);

/// An allowed interval for a number, with the wording of its error.
struct Range {
  double min = -kInf;
  double max = kInf;
  bool min_exclusive = false;
  bool max_exclusive = false;

  bool Contains(double v) const {
    const bool above = min_exclusive ? v > min : v >= min;
    const bool below = max_exclusive ? v < max : v <= max;
    return above && below;
  }
  std::string Describe() const {
    const auto n = [](double v) { return Short(v); };
    if (std::isinf(max)) return std::string("must be ") + (min_exclusive ? "> " : ">= ") + n(min);
    if (std::isinf(min)) return std::string("must be ") + (max_exclusive ? "< " : "<= ") + n(max);
    return "must be in " + std::string(min_exclusive ? "(" : "[") + n(min) + ", " + n(max) +
           (max_exclusive ? ")" : "]");
  }
};

inline Range Positive() { return {0.0, kInf, true, false}; }
inline Range NonNegative() { return {0.0, kInf, false, false}; }
inline Range Closed(double lo, double hi) { return {lo, hi, false, false}; }

/// Text safe for a one-line error: control bytes escaped (\n, \x1b), cut to about max_bytes
/// with "…" (never inside a UTF-8 character).
std::string Printable(std::string_view text, size_t max_bytes = 60);

/// Where errors point and where warnings go.
struct Context {
  std::string file;
  std::vector<std::string> set_paths;  ///< keys overridden by --set
  Warnings* warnings = nullptr;

  bool FromSet(const std::string& path) const {
    for (const auto& s : set_paths) {
      if (path == s || (path.size() > s.size() && path.compare(0, s.size(), s) == 0 &&
                        (path[s.size()] == '.' || path[s.size()] == '['))) {
        return true;
      }
    }
    return false;
  }
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& message) const {
    const std::string line =
        (mark.is_null() || FromSet(path)) ? kSetLine : std::to_string(mark.line + 1);
    // a key the file wrote may hold any bytes: the path is escaped like a value
    throw LoadError(file + ":" + line + ": " + (path.empty() ? "" : Printable(path, 120) + ": ") +
                    message);
  }
  void Warn(const std::string& message) const {
    const std::string line = file + ": warning: " + message;
    if (warnings != nullptr) {
      warnings->push_back(line);
    } else {
      std::cerr << line << '\n';
    }
  }
};

// value descriptions and scalar conversions: each conversion fails at the node with its path

/// A value as written ("nothing", a scalar, a short flat list, "a mapping"), printable.
std::string Describe(const YAML::Node& node);
/// " (got VALUE)" for an error line.
std::string Got(const YAML::Node& node);
/// Edit distance, for "did you mean".
size_t Levenshtein(const std::string& a, const std::string& b);
/// " (did you mean 'x'?)" for the closest candidate within a third of the word, else "".
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);
/// "a, b or c".
std::string JoinChoices(const std::vector<std::string>& choices);
/// A scalar without the "!" (quoted string) tag.
bool IsPlainScalar(const YAML::Node& node);
double ToNumber(const Context& ctx, const YAML::Node& node, const std::string& path);
int64_t ToInt(const Context& ctx, const YAML::Node& node, const std::string& path);
bool ToBool(const Context& ctx, const YAML::Node& node, const std::string& path);
std::string ToString(const Context& ctx, const YAML::Node& node, const std::string& path);
/// A list of numbers (of expected_size when not 0; 3 reads as [x, y, z]).
std::vector<double> ToNumberList(const Context& ctx, const YAML::Node& node,
                                 const std::string& path, size_t expected_size = 0);
Vec3 ToVec3(const Context& ctx, const YAML::Node& node, const std::string& path);
void CheckRange(const Context& ctx, const YAML::Node& node, const std::string& path,
                double value, const Range& range);

/// The one YAML document of a scenario's text: a LoadError for a syntax error, a file with no
/// document (empty or only comments) and a second document ("---", or anything after "...").
YAML::Node ReadSingleDocument(const Context& ctx, const std::string& text);
/// Refuses tags (!!str 10, !custom) anywhere below node, and nesting deeper than max_depth.
void RefuseTagsAndDeepNesting(const Context& ctx, const YAML::Node& node, const std::string& path,
                              int max_depth = 32);

/// Fails at a dotted key path of the document ("vehicles.a_max"), at the line of the deepest of
/// its keys that the file has (a key left at its default points at its section, or line 1).
[[noreturn]] void FailAtPath(const Context& ctx, const YAML::Node& doc, const std::string& path,
                             const std::string& message);

/// One mapping of the file: checks its keys against the allowed set and reads typed values.
class Section {
 public:
  Section(const Context& ctx, const YAML::Node& node, std::string path, YAML::Mark key_mark,
          std::vector<std::string> allowed)
      : ctx_(&ctx), path_(std::move(path)), mark_(key_mark), allowed_(std::move(allowed)) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) ctx.Fail(node.Mark(), path_, "expected a mapping of keys" + Got(node));
    for (const auto& pair : node) {
      const YAML::Node key = pair.first;
      if (!key.IsScalar()) ctx.Fail(key.Mark(), path_, "keys must be names" + Got(key));
      const std::string name = key.Scalar();
      const std::string key_path = PathOf(Printable(name, 40));
      if (std::find(allowed_.begin(), allowed_.end(), name) == allowed_.end()) {
        ctx.Fail(key.Mark(), key_path, "unknown key" + DidYouMean(name, allowed_));
      }
      if (Find(name) != nullptr) ctx.Fail(key.Mark(), key_path, "duplicate key");
      entries_.push_back({name, key.Mark(), pair.second});
    }
  }

  const std::string& path() const { return path_; }
  const YAML::Mark& mark() const { return mark_; }
  const Context& ctx() const { return *ctx_; }
  std::string PathOf(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  bool Has(const std::string& key) const { return Find(key) != nullptr; }
  /// The value of key (undefined when absent); a key written with no value is an error there.
  YAML::Node Value(const std::string& key) const {
    const Entry* e = FindValue(key);
    return e ? e->value : YAML::Node(YAML::NodeType::Undefined);
  }
  /// Where an error about key points: its value, or this section when the key is absent.
  YAML::Mark MarkOf(const std::string& key) const {
    const Entry* e = Find(key);
    return e ? e->value.Mark() : mark_;
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const {
    ctx_->Fail(MarkOf(key), PathOf(key), message);
  }

  double Number(const std::string& key, double fallback, const Range& range = {}) const {
    const Entry* e = FindValue(key);
    if (!e) return fallback;
    const double v = ToNumber(*ctx_, e->value, PathOf(key));
    CheckRange(*ctx_, e->value, PathOf(key), v, range);
    return v;
  }
  uint64_t Count(const std::string& key, uint64_t fallback, uint64_t min = 0,
                 uint64_t max = std::numeric_limits<int64_t>::max()) const {
    const Entry* e = FindValue(key);
    if (!e) return fallback;
    const int64_t v = ToInt(*ctx_, e->value, PathOf(key));
    if (v < 0 || static_cast<uint64_t>(v) < min || static_cast<uint64_t>(v) > max) {
      const std::string range =
          max == static_cast<uint64_t>(std::numeric_limits<int64_t>::max())
              ? "must be >= " + std::to_string(min)
              : "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
      ctx_->Fail(e->value.Mark(), PathOf(key), range + Got(e->value));
    }
    return static_cast<uint64_t>(v);
  }
  bool Bool(const std::string& key, bool fallback) const {
    const Entry* e = FindValue(key);
    return e ? ToBool(*ctx_, e->value, PathOf(key)) : fallback;
  }
  std::string String(const std::string& key, const std::string& fallback) const {
    const Entry* e = FindValue(key);
    return e ? ToString(*ctx_, e->value, PathOf(key)) : fallback;
  }
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const {
    const Entry* e = FindValue(key);
    if (!e) return fallback;
    const std::string v = ToString(*ctx_, e->value, PathOf(key));
    if (std::find(choices.begin(), choices.end(), v) == choices.end()) {
      ctx_->Fail(e->value.Mark(), PathOf(key),
                 "must be " + JoinChoices(choices) + Got(e->value) + DidYouMean(v, choices));
    }
    return v;
  }
  Vec3 Point(const std::string& key, const Vec3& fallback) const {
    const Entry* e = FindValue(key);
    return e ? ToVec3(*ctx_, e->value, PathOf(key)) : fallback;
  }
  Section Child(const std::string& key, std::vector<std::string> allowed) const {
    const Entry* e = Find(key);
    return Section(*ctx_, e ? e->value : YAML::Node(YAML::NodeType::Undefined), PathOf(key),
                   e ? e->key_mark : mark_, std::move(allowed));
  }

 private:
  struct Entry {
    std::string name;
    YAML::Mark key_mark;
    YAML::Node value;
  };
  const Entry* Find(const std::string& key) const {
    for (const auto& e : entries_) {
      if (e.name == key) return &e;
    }
    return nullptr;
  }
  // a key with nothing after it: the error points at the key, not at the next line's token
  const Entry* FindValue(const std::string& key) const {
    const Entry* e = Find(key);
    if (e != nullptr && e->value.IsNull()) {
      ctx_->Fail(e->key_mark, PathOf(key), "needs a value (got nothing)");
    }
    return e;
  }
  const Context* ctx_;
  std::string path_;
  YAML::Mark mark_;
  std::vector<std::string> allowed_;
  std::vector<Entry> entries_;
};

}  // namespace swarm3d::scenarios::yaml_reader
