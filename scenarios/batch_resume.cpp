#include "scenarios/batch_resume.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <limits>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "scenarios/output.h"
#include "scenarios/output_dir.h"
#include "scenarios/plot.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read it (is this a batch folder?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// One CSV line's fields (TrialsCsv's quoting: "..." with "" for a quote; no newlines inside).
std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

template <typename T>
bool ParseWhole(const std::string& text, T& out) {
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, out);
  return result.ec == std::errc() && result.ptr == end;
}

std::vector<std::string> Labels(const std::vector<Variant>& variants) {
  std::vector<std::string> labels;
  for (const Variant& v : variants) labels.push_back(v.label);
  return labels;
}

std::vector<std::string> StringList(const YAML::Node& node) {
  std::vector<std::string> out;
  if (node.IsSequence()) {
    for (const auto& item : node) out.push_back(item.as<std::string>());
  }
  return out;
}

BatchManifest ReadManifest(const fs::path& path) {
  BatchManifest m;
  try {
    const YAML::Node doc = YAML::Load(ReadFile(path));
    m.scenario = doc["scenario"].as<std::string>();
    m.scenario_hash = doc["scenario_hash"].as<std::string>();
    m.sets = StringList(doc["sets"]);
    m.variants = StringList(doc["variants"]);
    m.trials = doc["trials"].as<uint64_t>();
    m.trials_done = doc["trials_done"].as<uint64_t>();
    m.complete = doc["complete"].as<bool>();
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path.string() + ": not a batch manifest (" + e.msg + ")");
  }
  return m;
}

}  // namespace

BatchManifest ManifestOf(const BatchSpec& spec, const std::string& scenario_hash,
                         const BatchResult& result) {
  BatchManifest m;
  m.scenario = spec.path;
  m.scenario_hash = scenario_hash;
  m.sets = spec.sets;
  m.variants = Labels(spec.variants);
  m.trials = spec.trials;
  m.trials_done = result.DoneCount();
  m.complete = result.Complete();
  return m;
}

std::string BatchManifestJson(const BatchManifest& m) {
  JsonWriter json;
  json.BeginObject();
  json.Key("scenario");
  json.Value(m.scenario);
  json.Key("scenario_hash");
  json.Value(m.scenario_hash);
  json.Key("sets");
  json.BeginArray();
  for (const auto& s : m.sets) json.Value(s);
  json.EndArray();
  json.Key("variants");
  json.BeginArray();
  for (const auto& v : m.variants) json.Value(v);
  json.EndArray();
  json.Key("trials");
  json.Value(static_cast<int64_t>(m.trials));
  json.Key("trials_done");
  json.Value(static_cast<int64_t>(m.trials_done));
  json.Key("complete");
  json.Value(m.complete);
  json.EndObject();
  return json.str();
}

std::string ScenarioFileHash(const std::string& path) {
  const std::string bytes = ReadFile(path);
  uint64_t hash = 14695981039346656037ull;
  for (const unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

ResumeState ReadResumableBatch(const fs::path& dir, const BatchSpec& spec,
                               const std::string& scenario_hash) {
  const fs::path manifest_path = dir / "batch.json";
  ResumeState state;
  state.manifest = ReadManifest(manifest_path);
  const BatchManifest& m = state.manifest;
  const auto differs = [&](const std::string& what) {
    return std::runtime_error(manifest_path.string() + ": the folder holds another batch (" + what +
                              " differ); resume with the FILE, --trials, --set and --vary it "
                              "was started with");
  };
  if (m.scenario_hash != scenario_hash) throw differs("the scenario file's contents");
  if (m.sets != spec.sets) throw differs("the --set overrides");
  if (m.variants != Labels(spec.variants)) throw differs("the --vary variants");
  if (m.trials != spec.trials) throw differs("the --trials counts");

  const fs::path csv_path = dir / "trials.csv";
  std::istringstream csv(ReadFile(csv_path));
  std::string line;
  if (!std::getline(csv, line)) throw std::runtime_error(csv_path.string() + ": empty");
  const std::vector<std::string> header = CsvFields(line);
  const std::vector<std::string> head = {"variant", "trial", "seed", "ok", "error"};
  if (header.size() < head.size() || !std::equal(head.begin(), head.end(), header.begin())) {
    throw std::runtime_error(csv_path.string() + ": not a batch's trials.csv (header)");
  }
  const std::vector<std::string> labels = Labels(spec.variants);
  for (size_t row = 2; std::getline(csv, line); ++row) {
    const std::vector<std::string> f = CsvFields(line);
    const auto bad = [&](const std::string& why) {
      return std::runtime_error(csv_path.string() + ":" + std::to_string(row) + ": " + why);
    };
    if (f.size() != header.size()) throw bad("has " + std::to_string(f.size()) + " fields, not " + std::to_string(header.size()));
    TrialRecord t;
    const auto label = std::find(labels.begin(), labels.end(), f[0]);
    if (label == labels.end()) throw bad("unknown variant '" + f[0] + "'");
    t.variant = static_cast<size_t>(label - labels.begin());
    if (!ParseWhole(f[1], t.trial) || !ParseWhole(f[2], t.seed)) throw bad("bad trial or seed");
    if (f[3] != "0" && f[3] != "1") throw bad("ok must be 0 or 1");
    t.ok = f[3] == "1";
    t.error = f[4];
    t.done = true;
    // the reported figures as doubles: what trials.csv and summary.json are made of
    for (size_t k = head.size(); k < header.size() && t.ok; ++k) {
      double value = std::numeric_limits<double>::quiet_NaN();
      if (!f[k].empty() && !ParseWhole(f[k], value)) throw bad(header[k] + ": not a number");
      t.summary.emplace_back(header[k], value);
    }
    state.done.push_back(std::move(t));
  }
  if (state.done.size() != m.trials_done) {
    throw std::runtime_error(csv_path.string() + ": holds " + std::to_string(state.done.size()) +
                             " trials, batch.json says " + std::to_string(m.trials_done));
  }
  return state;
}

void WriteBatchFolder(const std::filesystem::path& dir, const BatchResult& result,
                      const BatchManifest& manifest, bool plot) {
  StagedOutputDir staged(dir);
  const std::vector<VariantSummary> summaries = SummarizeBatch(result);
  WriteFileAtomic(staged.staging() / "trials.csv", TrialsCsv(result));
  WriteFileAtomic(staged.staging() / "summary.json", BatchSummaryJson(result, summaries));
  WriteFileAtomic(staged.staging() / "batch.json", BatchManifestJson(manifest));
  if (plot && result.Complete()) {
    const std::string why = PlotTrials(result, staged.staging() / "trials.png");
    if (!why.empty()) std::cerr << "swarm3d batch: " << why << '\n';
  }
  staged.Commit();
}

BatchResult RunBatchInFolder(BatchSpec spec, const fs::path& dir, bool resume, bool plot,
                             const std::function<void(size_t kept)>& on_resume) {
  const std::string hash = ScenarioFileHash(spec.path);
  std::string started_as = spec.path;
  if (resume) {
    ResumeState state = ReadResumableBatch(dir, spec, hash);
    started_as = state.manifest.scenario;
    spec.prior = std::move(state.done);
    if (on_resume) on_resume(spec.prior.size());
  }
  const auto manifest = [&](const BatchResult& r) {
    BatchManifest m = ManifestOf(spec, hash, r);
    m.scenario = started_as;
    return m;
  };
  spec.checkpoint = [&](const BatchResult& partial) {
    WriteBatchFolder(dir, partial, manifest(partial), false);
  };
  const BatchResult result = RunBatch(spec);
  WriteBatchFolder(dir, result, manifest(result), plot);
  return result;
}

}  // namespace swarm3d::scenarios
