// Algorithm parameters as a typed key/value set with a schema, so the loader can validate any
// algorithm's params (and --set / tune can change them) without controllers parsing YAML.
#pragma once

#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace swarm3d::controllers {

enum class ParamKind { kBool, kInt, kNumber, kChoice, kNumberList };

using ParamValue = std::variant<bool, int64_t, double, std::string, std::vector<double>>;

/// One parameter an algorithm accepts: its key, kind, default, range and a line of doc.
struct ParamSpec {
  std::string key;
  ParamKind kind = ParamKind::kNumber;
  ParamValue default_value = 0.0;
  std::string doc;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  ///< kChoice
};

/// printf-style text of a parameter message with up to two numbers.
inline std::string FormatNumbers(const char* fmt, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

/// An error in one parameter; the loader turns it into "file:line: algorithm.KEY: message".
struct ParamError : std::runtime_error {
  ParamError(std::string key_in, const std::string& message)
      : std::runtime_error(message), key(std::move(key_in)) {}
  std::string key;
};

/// A setting that is legal but likely not what the user meant (a goal met at the start, a grid
/// whose network cannot connect). The loader prints it once per command as
/// "FILE: warning: KEY: message"; a key with a dot ("sensing.range") is a scenario key, any
/// other an algorithm parameter. ParamError keys follow the same rule.
struct ParamWarning {
  std::string key;
  std::string message;
};

/// Validated parameter values: every spec'd key is present (defaults filled in).
class ParamSet {
 public:
  void Set(const std::string& key, ParamValue value) { values_[key] = std::move(value); }
  bool Has(const std::string& key) const { return values_.count(key) != 0; }
  const std::map<std::string, ParamValue>& values() const { return values_; }

  double Number(const std::string& key) const {
    const ParamValue& v = At(key);
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* i = std::get_if<int64_t>(&v)) return static_cast<double>(*i);
    throw ParamError(key, "expected a number");
  }
  int64_t Int(const std::string& key) const { return Get<int64_t>(key, "expected an integer"); }
  bool Bool(const std::string& key) const { return Get<bool>(key, "expected true or false"); }
  const std::string& Choice(const std::string& key) const {
    return Get<std::string>(key, "expected a name");
  }
  const std::vector<double>& List(const std::string& key) const {
    return Get<std::vector<double>>(key, "expected a list of numbers");
  }

 private:
  const ParamValue& At(const std::string& key) const {
    auto it = values_.find(key);
    if (it == values_.end()) throw ParamError(key, "missing");
    return it->second;
  }
  template <typename T>
  const T& Get(const std::string& key, const char* what) const {
    const ParamValue& v = At(key);
    if (const auto* t = std::get_if<T>(&v)) return *t;
    throw ParamError(key, what);
  }
  std::map<std::string, ParamValue> values_;
};

/// A spec with its key, kind, default and doc; range and choices are the caller's to set.
inline ParamSpec Spec(std::string key, ParamKind kind, ParamValue default_value, std::string doc) {
  ParamSpec spec;
  spec.key = std::move(key);
  spec.kind = kind;
  spec.default_value = std::move(default_value);
  spec.doc = std::move(doc);
  return spec;
}

/// A spec bounded below by min (exclusive when min_exclusive); no bound by default.
inline ParamSpec NumberSpec(std::string key, ParamKind kind, ParamValue default_value,
                            std::string doc,
                            double min = -std::numeric_limits<double>::infinity(),
                            bool min_exclusive = false) {
  ParamSpec spec = Spec(std::move(key), kind, std::move(default_value), std::move(doc));
  spec.min = min;
  spec.min_exclusive = min_exclusive;
  return spec;
}

/// A choice spec: one of `choices`.
inline ParamSpec ChoiceSpec(std::string key, std::string default_value, std::string doc,
                            std::vector<std::string> choices) {
  ParamSpec spec = Spec(std::move(key), ParamKind::kChoice, std::move(default_value), std::move(doc));
  spec.choices = std::move(choices);
  return spec;
}

/// A set with each spec's default.
inline ParamSet DefaultParams(const std::vector<ParamSpec>& specs) {
  ParamSet set;
  for (const auto& s : specs) set.Set(s.key, s.default_value);
  return set;
}

}  // namespace swarm3d::controllers
