// Trial records as bytes, for the ranks of an MPI job: what a worker rank sends rank 0, and the
// whole batch rank 0 sends back. Numbers travel as their bits, so a decoded record is the record.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenarios/batch.h"

namespace swarm3d::scenarios {

/// Little-endian fields appended to a byte string.
class ByteWriter {
 public:
  void U64(uint64_t v);
  void Byte(uint8_t v) { out_.push_back(static_cast<char>(v)); }
  void Number(double v);  ///< its bits
  void Text(const std::string& s);
  std::string Take() { return std::move(out_); }

 private:
  std::string out_;
};

/// The fields a ByteWriter wrote, in order; throws std::runtime_error past the end.
class ByteReader {
 public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  uint64_t U64();
  uint8_t Byte();
  double Number();
  std::string Text();
  bool AtEnd() const { return at_ == in_.size(); }

 private:
  void Need(uint64_t n) const;
  const std::string& in_;
  size_t at_ = 0;
};

/// One trial record as bytes.
std::string EncodeTrial(const TrialRecord& record);
/// The record EncodeTrial wrote; throws std::runtime_error on bytes it did not write.
TrialRecord DecodeTrial(const std::string& bytes);

/// Every record of a batch as bytes, and back (same order).
std::string EncodeTrials(const std::vector<TrialRecord>& records);
std::vector<TrialRecord> DecodeTrials(const std::string& bytes);

}  // namespace swarm3d::scenarios
