#include "scenarios/trial_codec.h"

#include <bit>
#include <cstring>
#include <stdexcept>
#include <variant>

namespace swarm3d::scenarios {
namespace {

// the kind byte of a summary value, in SummaryValue's alternative order
enum class Kind : uint8_t { kBool, kInt, kNumber, kText, kList };

void Write(ByteWriter& w, const TrialRecord& r) {
  w.Byte(r.done ? 1 : 0);
  w.U64(r.variant);
  w.U64(r.trial);
  w.U64(r.seed);
  w.Byte(r.ok ? 1 : 0);
  w.Text(r.error);
  w.U64(r.summary.size());
  for (const auto& [key, value] : r.summary) {
    w.Text(key);
    w.Byte(static_cast<uint8_t>(value.index()));
    if (const auto* b = std::get_if<bool>(&value)) {
      w.Byte(*b ? 1 : 0);
    } else if (const auto* i = std::get_if<int64_t>(&value)) {
      w.U64(static_cast<uint64_t>(*i));
    } else if (const auto* d = std::get_if<double>(&value)) {
      w.Number(*d);
    } else if (const auto* s = std::get_if<std::string>(&value)) {
      w.Text(*s);
    } else {
      const auto& list = std::get<std::vector<double>>(value);
      w.U64(list.size());
      for (double v : list) w.Number(v);
    }
  }
}

TrialRecord Read(ByteReader& r) {
  TrialRecord t;
  t.done = r.Byte() != 0;
  t.variant = r.U64();
  t.trial = r.U64();
  t.seed = r.U64();
  t.ok = r.Byte() != 0;
  t.error = r.Text();
  const uint64_t entries = r.U64();
  for (uint64_t e = 0; e < entries; ++e) {
    std::string key = r.Text();
    switch (static_cast<Kind>(r.Byte())) {
      case Kind::kBool:
        t.summary.emplace_back(std::move(key), r.Byte() != 0);
        break;
      case Kind::kInt:
        t.summary.emplace_back(std::move(key), static_cast<int64_t>(r.U64()));
        break;
      case Kind::kNumber:
        t.summary.emplace_back(std::move(key), r.Number());
        break;
      case Kind::kText:
        t.summary.emplace_back(std::move(key), r.Text());
        break;
      case Kind::kList: {
        const uint64_t n = r.U64();
        std::vector<double> list;
        for (uint64_t k = 0; k < n; ++k) list.push_back(r.Number());
        t.summary.emplace_back(std::move(key), std::move(list));
        break;
      }
      default:
        throw std::runtime_error("trial record: unknown value kind");
    }
  }
  return t;
}

}  // namespace

void ByteWriter::U64(uint64_t v) {
  for (int b = 0; b < 8; ++b) out_.push_back(static_cast<char>((v >> (8 * b)) & 0xFFu));
}
void ByteWriter::Number(double v) { U64(std::bit_cast<uint64_t>(v)); }
void ByteWriter::Text(const std::string& s) {
  U64(s.size());
  out_ += s;
}

void ByteReader::Need(uint64_t n) const {
  if (n > in_.size() - at_) throw std::runtime_error("message: truncated bytes");
}
uint64_t ByteReader::U64() {
  Need(8);
  uint64_t v = 0;
  for (size_t b = 0; b < 8; ++b)
    v |= static_cast<uint64_t>(static_cast<uint8_t>(in_[at_ + b])) << (8 * b);
  at_ += 8;
  return v;
}
uint8_t ByteReader::Byte() {
  Need(1);
  return static_cast<uint8_t>(in_[at_++]);
}
double ByteReader::Number() { return std::bit_cast<double>(U64()); }
std::string ByteReader::Text() {
  const uint64_t n = U64();
  Need(n);
  std::string s = in_.substr(at_, n);
  at_ += n;
  return s;
}

std::string EncodeTrial(const TrialRecord& record) {
  ByteWriter w;
  Write(w, record);
  return w.Take();
}

TrialRecord DecodeTrial(const std::string& bytes) {
  ByteReader r(bytes);
  TrialRecord t = Read(r);
  if (!r.AtEnd()) throw std::runtime_error("trial record: bytes after the record");
  return t;
}

std::string EncodeTrials(const std::vector<TrialRecord>& records) {
  ByteWriter w;
  w.U64(records.size());
  for (const TrialRecord& t : records) Write(w, t);
  return w.Take();
}

std::vector<TrialRecord> DecodeTrials(const std::string& bytes) {
  ByteReader r(bytes);
  const uint64_t count = r.U64();
  // every record takes at least 42 bytes: a count beyond that is not one EncodeTrials wrote
  if (count > bytes.size() / 42) throw std::runtime_error("trial records: bad count");
  std::vector<TrialRecord> records;
  records.reserve(count);
  for (uint64_t k = 0; k < count; ++k) records.push_back(Read(r));
  if (!r.AtEnd()) throw std::runtime_error("trial records: bytes after the records");
  return records;
}

}  // namespace swarm3d::scenarios
