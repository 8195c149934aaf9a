// Schema of the `expect:` block:
//
//   expect:
//     seeds: 10                       trials world.trial + 0 … 9 (default 1: the scenario's own)
//     success: true                   a value: every trial's summary entry equals it
//     collisions: 0
//     occupancy: {min: 1}             min / max: every trial's value within the bounds
//     rounds_to_full: {max: 120, mean: {max: 60}, p90: {max: 100}}
//                                     mean, median, sd, p0 … p100 (quantile over the trials,
//                                     linear between order statistics): a bound on the statistic
//     success_rate: {min: 0.95}       the share of trials whose success is true
//
// A time-to-event key's "never" (−1) counts as +∞: it fails every max and passes every min.
#include "scenarios/expect_schema.h"

#include <algorithm>
#include <charconv>
#include <string>
#include <vector>

namespace swarm3d::scenarios {
namespace {

using yaml_reader::Context;
using yaml_reader::Got;
using yaml_reader::Section;

constexpr char kSuccessRate[] = "success_rate";
constexpr char kSeeds[] = "seeds";

// "p90" → 0.9; false for anything but p0 … p100
bool ParseQuantile(const std::string& name, double& quantile) {
  if (name.size() < 2 || name[0] != 'p') return false;
  int percent = -1;
  const char* end = name.data() + name.size();
  const auto [ptr, ec] = std::from_chars(name.data() + 1, end, percent);
  if (ec != std::errc() || ptr != end || percent < 0 || percent > 100) return false;
  if (name.size() > 2 && name[1] == '0') return false;  // p05 reads as a typo of p5 or p50
  quantile = percent / 100.0;
  return true;
}

// {min: a, max: b}: at least one, min <= max
void ReadBounds(const Section& s, Expectation& e) {
  if (!s.Has("min") && !s.Has("max")) s.ctx().Fail(s.mark(), s.path(), "needs min, max or both");
  e.min = s.Number("min", e.min);
  e.max = s.Number("max", e.max);
  if (e.min > e.max) s.Fail("max", "must be >= min (" + yaml_reader::Short(e.min) + ")");
}

// a value written as the entry's type
controllers::SummaryValue ReadEquals(const Context& ctx, const YAML::Node& node,
                                     const std::string& path,
                                     const controllers::SummaryValue& type) {
  if (std::holds_alternative<bool>(type)) return yaml_reader::ToBool(ctx, node, path);
  if (std::holds_alternative<int64_t>(type)) return yaml_reader::ToInt(ctx, node, path);
  if (std::holds_alternative<double>(type)) return yaml_reader::ToNumber(ctx, node, path);
  return yaml_reader::ToString(ctx, node, path);
}

bool IsNumeric(const controllers::SummaryValue& v) {
  return std::holds_alternative<int64_t>(v) || std::holds_alternative<double>(v);
}

// one key's expectations: a value, or a mapping of bounds and statistics
void ReadKey(const Section& expect, const std::string& key, const controllers::SummaryValue& type,
             std::vector<Expectation>& out) {
  const Context& ctx = expect.ctx();
  const YAML::Node node = expect.Value(key);
  const std::string path = expect.PathOf(key);
  Expectation base;
  base.key = key;
  base.line = node.Mark().is_null() || ctx.FromSet(path) ? 0 : node.Mark().line + 1;
  if (!node.IsMap()) {
    base.kind = Expectation::Kind::kEquals;
    base.equals = ReadEquals(ctx, node, path, type);
    out.push_back(base);
    return;
  }
  if (!IsNumeric(type)) {
    ctx.Fail(node.Mark(), path,
             std::string("bounds and statistics take numbers; this entry is ") +
                 (std::holds_alternative<bool>(type) ? "true or false (write " + key +
                                                           ": true, or bound success_rate)"
                                                     : "text (write " + key + ": VALUE)"));
  }
  // the allowed names: bounds, the named statistics, and whichever pNN is written
  std::vector<std::string> allowed = {"min", "max", "mean", "median", "sd"};
  for (const auto& pair : node) {
    if (!pair.first.IsScalar()) continue;  // Section names the mistake
    const std::string name = pair.first.Scalar();
    double q = 0.0;
    if (ParseQuantile(name, q)) {
      allowed.push_back(name);
    } else if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      ctx.Fail(pair.first.Mark(), path + "." + name,
               "unknown key" + yaml_reader::DidYouMean(name, allowed) +
                   "; an entry takes min, max (every trial), mean, median, sd or p0 … p100 "
                   "(over the trials)");
    }
  }
  const Section s(ctx, node, path, node.Mark(), allowed);
  if (s.Has("min") || s.Has("max")) {
    Expectation each = base;
    each.kind = Expectation::Kind::kEachBound;
    ReadBounds(s, each);
    out.push_back(each);
  }
  // the statistics in the order written
  for (const auto& pair : node) {
    const std::string name = pair.first.Scalar();
    if (name == "min" || name == "max") continue;
    Expectation stat = base;
    stat.kind = Expectation::Kind::kStatistic;
    if (name == "mean") {
      stat.statistic = Expectation::Statistic::kMean;
    } else if (name == "median") {
      stat.statistic = Expectation::Statistic::kMedian;
    } else if (name == "sd") {
      stat.statistic = Expectation::Statistic::kSd;
    } else {
      stat.statistic = Expectation::Statistic::kQuantile;
      ParseQuantile(name, stat.quantile);
    }
    const YAML::Node bounds = s.Value(name);
    if (!bounds.IsMap()) {
      s.Fail(name, "expected a mapping of min and/or max, e.g. {max: 40}" + Got(bounds));
    }
    ReadBounds(s.Child(name, {"min", "max"}), stat);
    out.push_back(stat);
  }
  if (out.empty() || out.back().key != key) {
    ctx.Fail(node.Mark(), path, "needs min, max, mean, median, sd or pNN");
  }
}

}  // namespace

ExpectSpec LoadExpect(const Section& root, const std::string& algorithm,
                      const controllers::Summary& prototype) {
  ExpectSpec spec;
  if (!root.Has("expect")) return spec;
  const Context& ctx = root.ctx();
  const YAML::Node node = root.Value("expect");
  if (!node.IsMap() || node.size() == 0) {
    ctx.Fail(node.Mark(), "expect", "expected a mapping of summary keys to expectations" + Got(node));
  }
  // keys first, with a message that says which keys this scenario's runs report
  std::vector<std::string> allowed = {kSeeds, kSuccessRate};
  for (const auto& [key, value] : prototype) allowed.push_back(key);
  for (const auto& pair : node) {
    if (!pair.first.IsScalar()) continue;  // Section names the mistake
    const std::string key = pair.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::vector<std::string> keys;
    for (size_t i = 2; i < allowed.size(); ++i) {
      if (allowed[i] != "wall_time_s") keys.push_back(allowed[i]);
    }
    ctx.Fail(pair.first.Mark(), "expect." + key,
             "not a summary key of algorithm '" + algorithm + "'" +
                 yaml_reader::DidYouMean(key, allowed) + "; its runs report " +
                 yaml_reader::JoinChoices(keys) + ", and success_rate over seeds");
  }
  const Section s(ctx, node, "expect", root.MarkOf("expect"), allowed);
  spec.seeds = s.Count(kSeeds, 1, 1, 100000);
  for (const auto& pair : node) {
    const std::string key = pair.first.Scalar();
    if (key == kSeeds) continue;
    if (key == kSuccessRate) {
      Expectation rate;
      rate.key = key;
      rate.kind = Expectation::Kind::kSuccessRate;
      rate.line = pair.second.Mark().is_null() ? 0 : pair.second.Mark().line + 1;
      if (pair.second.IsMap()) {
        ReadBounds(s.Child(key, {"min", "max"}), rate);
      } else {
        rate.min = rate.max = s.Number(key, 0.0);
      }
      if (rate.min > 1.0 || rate.max < 0.0) s.Fail(key, "a share of trials is in [0, 1]");
      spec.items.push_back(rate);
      continue;
    }
    const auto entry = std::find_if(prototype.begin(), prototype.end(),
                                    [&](const auto& p) { return p.first == key; });
    if (key == "wall_time_s") {
      s.Fail(key, "is the machine's wall time, which differs run to run; bound sim_time_s");
    }
    if (std::holds_alternative<std::vector<double>>(entry->second)) {
      s.Fail(key, "is a list of numbers; expectations take one value per run");
    }
    ReadKey(s, key, entry->second, spec.items);
  }
  return spec;
}

}  // namespace swarm3d::scenarios
