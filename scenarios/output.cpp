#include "scenarios/output.h"

#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace swarm3d::scenarios {

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string JsonQuote(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(c));
          out += escaped;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

void JsonWriter::Indent() {
  out_ += '\n';
  out_.append(2 * first_.size(), ' ');
}

void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (first_.empty()) return;
  if (!first_.back()) out_ += ',';
  first_.back() = false;
  Indent();
}

void JsonWriter::BeginObject() {
  BeforeValue();
  out_ += '{';
  first_.push_back(true);
}

void JsonWriter::EndObject() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) Indent();
  out_ += '}';
  if (first_.empty()) out_ += '\n';
}

void JsonWriter::BeginArray() {
  BeforeValue();
  out_ += '[';
  first_.push_back(true);
}

void JsonWriter::EndArray() {
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) Indent();
  out_ += ']';
  if (first_.empty()) out_ += '\n';
}

void JsonWriter::Key(std::string_view key) {
  BeforeValue();
  out_ += JsonQuote(key);
  out_ += ": ";
  after_key_ = true;
}

void JsonWriter::Value(bool value) {
  BeforeValue();
  out_ += value ? "true" : "false";
}

void JsonWriter::Value(int64_t value) {
  BeforeValue();
  out_ += std::to_string(value);
}

void JsonWriter::Value(double value) {
  BeforeValue();
  out_ += std::isfinite(value) ? FormatNumber(value) : "null";
}

void JsonWriter::Value(std::string_view value) {
  BeforeValue();
  out_ += JsonQuote(value);
}

void JsonWriter::Value(const std::vector<double>& values) {
  // number lists stay on one line
  BeforeValue();
  out_ += '[';
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out_ += ", ";
    out_ += std::isfinite(values[i]) ? FormatNumber(values[i]) : "null";
  }
  out_ += ']';
}

void JsonWriter::Variant(const controllers::SummaryValue& value) {
  std::visit([this](const auto& v) { Value(v); }, value);
}

std::string SummaryJson(const controllers::Summary& summary) {
  JsonWriter json;
  json.BeginObject();
  for (const auto& [key, value] : summary) {
    json.Key(key);
    json.Variant(value);
  }
  json.EndObject();
  return json.str();
}

namespace {

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

}  // namespace

std::string MetricsCsv(const std::vector<std::string>& columns,
                       const std::vector<std::vector<double>>& rows) {
  std::string out;
  for (size_t i = 0; i < columns.size(); ++i) {
    if (i > 0) out += ',';
    out += CsvField(columns[i]);
  }
  out += '\n';
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i > 0) out += ',';
      out += FormatNumber(row[i]);
    }
    out += '\n';
  }
  return out;
}

void WriteFileAtomic(const std::filesystem::path& path, std::string_view content) {
  // a temp name unique across processes and threads, in the target's folder so rename is atomic
  static std::atomic<uint64_t> counter{0};
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (out) out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temp, ignored);
      throw std::runtime_error("cannot write " + path.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw std::runtime_error("cannot write " + path.string() + ": " + ec.message());
  }
}

void EnsureWritableDir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create output folder " + dir.string() + ": " + ec.message());
  }
  if (!std::filesystem::is_directory(dir)) {
    throw std::runtime_error("output folder " + dir.string() + " is not a folder");
  }
  // probe with a real write, since permissions alone do not tell (read-only mounts, quotas)
  const std::filesystem::path probe = dir / (".swarm3d-probe-" + std::to_string(::getpid()));
  std::ofstream out(probe, std::ios::binary | std::ios::trunc);
  out << "probe\n";
  out.close();
  const bool ok = static_cast<bool>(out);
  std::filesystem::remove(probe, ec);
  if (!ok) throw std::runtime_error("cannot write into output folder " + dir.string());
}

}  // namespace swarm3d::scenarios
