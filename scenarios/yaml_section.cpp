#include "scenarios/yaml_section.h"

#include <cctype>
#include <charconv>
#include <sstream>
#include <system_error>

namespace swarm3d::scenarios::yaml_reader {

std::string Short(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return node.Tag() == "!" ? "\"" + node.Scalar() + "\"" : node.Scalar();
  if (node.IsSequence()) {
    // short lists of scalars read best as written
    bool flat = node.size() <= 8;
    for (size_t i = 0; flat && i < node.size(); ++i) flat = node[i].IsScalar();
    if (!flat) return "a list of " + std::to_string(node.size());
    std::string out = "[";
    for (size_t i = 0; i < node.size(); ++i) out += (i ? ", " : "") + node[i].Scalar();
    return out + "]";
  }
  return "a mapping";
}

std::string Got(const YAML::Node& node) { return " (got " + Describe(node) + ")"; }

/// Edit distance, for "did you mean".
size_t Levenshtein(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// " (did you mean 'x'?)" for the closest candidate within a third of the word, else "".
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  size_t best_distance = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const size_t d = Levenshtein(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = &c;
    }
  }
  return best ? " (did you mean '" + *best + "'?)" : "";
}

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string out;
  for (size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
    out += choices[i];
  }
  return out;
}

// scalar conversions: each fails at the node with its path

bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

double ToNumber(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (IsPlainScalar(node)) {
    std::string_view text = node.Scalar();
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!text.empty() && ec == std::errc() && end == text.data() + text.size() &&
        std::isfinite(value)) {
      return value;
    }
  }
  ctx.Fail(node.Mark(), path, "expected a number" + Got(node));
}

int64_t ToInt(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (IsPlainScalar(node)) {
    std::string_view text = node.Scalar();
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    int64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (!text.empty() && ec == std::errc() && end == text.data() + text.size()) return value;
  }
  ctx.Fail(node.Mark(), path, "expected a whole number" + Got(node));
}

bool ToBool(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (IsPlainScalar(node)) {
    std::string text = node.Scalar();
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (text == "true" || text == "yes" || text == "on") return true;
    if (text == "false" || text == "no" || text == "off") return false;
  }
  ctx.Fail(node.Mark(), path, "expected true or false" + Got(node));
}

std::string ToString(const Context& ctx, const YAML::Node& node, const std::string& path) {
  if (node.IsScalar()) return node.Scalar();
  ctx.Fail(node.Mark(), path, "expected a name" + Got(node));
}

std::vector<double> ToNumberList(const Context& ctx, const YAML::Node& node,
                                 const std::string& path, size_t expected_size) {
  const std::string what =
      expected_size == 3 ? "expected [x, y, z]"
                         : (expected_size ? "expected a list of " + std::to_string(expected_size) +
                                                " numbers"
                                          : "expected a list of numbers");
  if (!node.IsSequence() || (expected_size && node.size() != expected_size)) {
    ctx.Fail(node.Mark(), path, what + Got(node));
  }
  std::vector<double> values;
  for (size_t i = 0; i < node.size(); ++i) {
    values.push_back(ToNumber(ctx, node[i], path + "[" + std::to_string(i) + "]"));
  }
  return values;
}

Vec3 ToVec3(const Context& ctx, const YAML::Node& node, const std::string& path) {
  const std::vector<double> v = ToNumberList(ctx, node, path, 3);
  return {v[0], v[1], v[2]};
}

void CheckRange(const Context& ctx, const YAML::Node& node, const std::string& path,
                double value, const Range& range) {
  if (!range.Contains(value)) ctx.Fail(node.Mark(), path, range.Describe() + Got(node));
}

}  // namespace swarm3d::scenarios::yaml_reader
