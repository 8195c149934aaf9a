#include "scenarios/check.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "scenarios/cli.h"
#include "scenarios/output.h"
#include "scenarios/work_pool.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

bool IsScenarioFile(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".yaml" || ext == ".yml";
}

// "12.345" for the report's time attributes
std::string Millis(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", s);
  return text;
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f s", s);
  return text;
}

// what XML 1.0 can hold: escaped markup, no control characters but tab and newline
std::string XmlEscape(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (c >= 0x20 || c == '\t' || c == '\n') {
          out += static_cast<char>(c);
        } else {
          out += '?';
        }
    }
  }
  return out;
}

// the failing figures of a case, "; "-joined
std::string FailureText(const CaseResult& c) {
  std::string text;
  for (const std::string& e : c.outcome.errors) text += (text.empty() ? "" : "; ") + e;
  for (const ExpectationResult& r : c.outcome.results) {
    if (!r.passed) text += (text.empty() ? "" : "; ") + r.Text();
  }
  return text;
}

// the trial to rerun: the first that threw, else the first failing expectation's
std::optional<uint64_t> RerunTrial(const CaseResult& c) {
  if (c.outcome.first_error_trial) return c.outcome.first_error_trial;
  for (const ExpectationResult& r : c.outcome.results) {
    if (!r.passed && r.rerun_trial) return r.rerun_trial;
  }
  return std::nullopt;
}

std::string CaseName(const CaseResult& c) {
  return c.check->scenario.name + " (" + TrialsText(c) + ", seed " +
         std::to_string(c.check->scenario.world.seed) + ")";
}

}  // namespace

std::vector<std::string> FindScenarioFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  const auto add = [&](const std::string& f) {
    if (std::find(files.begin(), files.end(), f) == files.end()) files.push_back(f);
  };
  for (const std::string& path : paths) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) throw UsageError(path + ": no such file or folder");
    if (!fs::is_directory(status)) {
      add(path);
      continue;
    }
    std::vector<std::string> found;
    fs::recursive_directory_iterator it(path, fs::directory_options::skip_permission_denied, ec);
    if (ec) throw UsageError(path + ": cannot list the folder: " + ec.message());
    for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) throw UsageError(path + ": cannot list the folder: " + ec.message());
      const std::string name = it->path().filename().string();
      if (!name.empty() && name[0] == '.') {
        if (it->is_directory(ec)) it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file(ec) && IsScenarioFile(it->path())) {
        found.push_back(it->path().lexically_normal().string());
      }
    }
    std::sort(found.begin(), found.end());
    for (const std::string& f : found) add(f);
  }
  return files;
}

std::vector<CaseResult> RunCheck(const CheckSpec& spec) {
  // one job per case and trial, case-major, so long cases start early in the list
  struct Job {
    size_t c;
    uint64_t t;
  };
  std::vector<Job> jobs;
  std::vector<CaseResult> results(spec.cases.size());
  for (size_t c = 0; c < spec.cases.size(); ++c) {
    results[c].check = &spec.cases[c];
    results[c].trials.resize(spec.cases[c].scenario.expect.seeds);
    for (uint64_t t = 0; t < spec.cases[c].scenario.expect.seeds; ++t) jobs.push_back({c, t});
  }
  std::vector<double> wall_s(jobs.size(), 0.0);
  RunJobs(
      jobs.size(), spec.jobs,
      [&](size_t j) {
        Scenario scenario = spec.cases[jobs[j].c].scenario;
        scenario.render.enabled = false;
        scenario.world.trial += jobs[j].t;
        TrialRecord& record = results[jobs[j].c].trials[jobs[j].t];
        record.trial = scenario.world.trial;
        record.seed = scenario.world.seed;
        try {
          RunOptions options;
          options.allow_frames = false;
          RunResult run = spec.run ? spec.run(scenario) : RunScenario(scenario, options);
          wall_s[j] = run.wall_time_s;
          record.summary = std::move(run.summary);
          record.ok = true;
        } catch (const std::exception& e) {
          record.error = e.what();
        }
      },
      spec.progress);
  for (size_t j = 0; j < jobs.size(); ++j) results[jobs[j].c].wall_time_s += wall_s[j];
  for (CaseResult& r : results) {
    r.outcome = CheckExpectations(r.check->scenario.expect, r.trials);
  }
  return results;
}

std::string TrialsText(const CaseResult& c) {
  const uint64_t first = c.check->scenario.world.trial;
  const uint64_t n = c.check->scenario.expect.seeds;
  if (n == 1) return "trial " + std::to_string(first);
  return "trials " + std::to_string(first) + "-" + std::to_string(first + n - 1);
}

std::string RerunCommand(const CaseResult& c, uint64_t trial) {
  std::string command = "swarm3d run " + c.check->path;
  // expectations do not change a run
  for (const std::string& set : c.check->sets) {
    if (set.rfind("expect.", 0) != 0) command += " --set " + set;
  }
  return command + " --set trial=" + std::to_string(trial);
}

std::string CaseLine(const CaseResult& c) {
  const std::string head = (c.outcome.passed ? "PASS  " : "FAIL  ") + c.check->path + "  ";
  const size_t n = c.outcome.results.size();
  if (c.outcome.passed) {
    return head + std::to_string(n) + (n == 1 ? " expectation, " : " expectations, ") +
           TrialsText(c) + ", " + Seconds(c.wall_time_s);
  }
  std::string line = head + FailureText(c);
  if (const auto trial = RerunTrial(c)) {
    line += "  [seed " + std::to_string(c.check->scenario.world.seed) + ", trial " +
            std::to_string(*trial) + ": " + RerunCommand(c, *trial) + "]";
  }
  return line;
}

std::string JUnitXml(const std::vector<CaseResult>& results, double wall_time_s) {
  size_t failures = 0, errors = 0;
  for (const CaseResult& c : results) {
    if (!c.outcome.errors.empty()) {
      ++errors;
    } else if (!c.outcome.passed) {
      ++failures;
    }
  }
  const std::string counts = " tests=\"" + std::to_string(results.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                             "\" time=\"" + Millis(wall_time_s) + "\"";
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"swarm3d check\"" +
                    counts + ">\n  <testsuite name=\"swarm3d check\"" + counts + ">\n";
  for (const CaseResult& c : results) {
    xml += "    <testcase classname=\"" + XmlEscape(c.check->path) + "\" name=\"" +
           XmlEscape(CaseName(c)) + "\" file=\"" + XmlEscape(c.check->path) + "\" time=\"" +
           Millis(c.wall_time_s) + "\"";
    // every figure, passing or not, then the command to rerun
    std::string body;
    for (const std::string& e : c.outcome.errors) body += "error: " + e + "\n";
    for (const ExpectationResult& r : c.outcome.results) {
      body += std::string(r.passed ? "pass: " : "FAIL: ") + r.Text() + "\n";
    }
    if (const auto trial = RerunTrial(c)) body += "rerun: " + RerunCommand(c, *trial) + "\n";
    if (c.outcome.passed) {
      xml += ">\n      <system-out>" + XmlEscape(body) + "</system-out>\n    </testcase>\n";
      continue;
    }
    const char* tag = c.outcome.errors.empty() ? "failure" : "error";
    xml += ">\n      <" + std::string(tag) + " message=\"" + XmlEscape(FailureText(c)) +
           "\" type=\"" + (c.outcome.errors.empty() ? "expectation" : "run") + "\">" +
           XmlEscape(body) + "</" + tag + ">\n    </testcase>\n";
  }
  return xml + "  </testsuite>\n</testsuites>\n";
}

std::string CheckJson(const std::vector<CaseResult>& results) {
  JsonWriter json;
  json.BeginObject();
  size_t passed = 0;
  for (const CaseResult& c : results) passed += c.outcome.passed ? 1 : 0;
  json.Key("cases");
  json.Value(static_cast<int64_t>(results.size()));
  json.Key("passed");
  json.Value(static_cast<int64_t>(passed));
  json.Key("results");
  json.BeginArray();
  for (const CaseResult& c : results) {
    json.BeginObject();
    json.Key("path");
    json.Value(c.check->path);
    json.Key("scenario");
    json.Value(c.check->scenario.name);
    json.Key("seed");
    json.Value(static_cast<int64_t>(c.check->scenario.world.seed));
    json.Key("first_trial");
    json.Value(static_cast<int64_t>(c.check->scenario.world.trial));
    json.Key("trials");
    json.Value(static_cast<int64_t>(c.check->scenario.expect.seeds));
    json.Key("passed");
    json.Value(c.outcome.passed);
    json.Key("wall_time_s");
    json.Value(c.wall_time_s);
    json.Key("errors");
    json.BeginArray();
    for (const std::string& e : c.outcome.errors) json.Value(e);
    json.EndArray();
    json.Key("expectations");
    json.BeginArray();
    for (const ExpectationResult& r : c.outcome.results) {
      json.BeginObject();
      json.Key("key");
      json.Value(r.expectation->key);
      json.Key("passed");
      json.Value(r.passed);
      json.Key("figure");
      json.Value(r.figure);
      json.Key("bound");
      json.Value(r.bound);
      json.Key("text");
      json.Value(r.Text());
      if (r.rerun_trial) {
        json.Key("rerun");
        json.Value(RerunCommand(c, *r.rerun_trial));
      }
      json.EndObject();
    }
    json.EndArray();
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.str();
}

}  // namespace swarm3d::scenarios
