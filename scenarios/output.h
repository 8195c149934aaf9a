// Run outputs: metrics.csv and summary.json text, a small JSON writer, and atomic file writes
// (temp file in the same folder + rename), so a reader never sees a half-written file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/algorithm.h"

namespace swarm3d::scenarios {

/// Shortest text that reads back to the same double ("0.1", "3", "1e-07"); NaN/inf as "nan"/"inf".
std::string FormatNumber(double value);

/// A JSON document built in order, pretty-printed with two-space indents.
class JsonWriter {
 public:
  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();
  /// Names the next value inside an object.
  void Key(std::string_view key);
  void Value(bool value);
  void Value(int64_t value);
  /// Finite numbers in shortest round-trip form; NaN and infinities as null (JSON has neither).
  void Value(double value);
  void Value(std::string_view value);
  void Value(const char* value) { Value(std::string_view(value)); }
  void Value(const std::vector<double>& values);
  /// Whichever alternative the summary value holds.
  void Variant(const controllers::SummaryValue& value);
  /// The document so far, ending in a newline once the outermost value is closed.
  const std::string& str() const { return out_; }

 private:
  void BeforeValue();
  void Indent();
  std::string out_;
  std::vector<bool> first_;  ///< per open container: no element written yet
  bool after_key_ = false;
};

/// Quotes and escapes a string for JSON.
std::string JsonQuote(std::string_view text);
/// summary.json: one object with the entries in order.
std::string SummaryJson(const controllers::Summary& summary);
/// metrics.csv: a header line of the columns, then one line per row.
std::string MetricsCsv(const std::vector<std::string>& columns,
                       const std::vector<std::vector<double>>& rows);

/// Writes content to path through a temp file in the same folder and a rename; throws
/// std::runtime_error naming the path on failure and leaves no temp file behind.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);
/// Creates dir (and parents) and checks a file can be written in it; throws std::runtime_error
/// naming the folder otherwise.
void EnsureWritableDir(const std::filesystem::path& dir);

}  // namespace swarm3d::scenarios
