// Trial records through bytes, as they travel between the ranks of an MPI job: every field and
// every kind of summary value comes back bit for bit; bytes it did not write are refused.
#include "scenarios/trial_codec.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

namespace swarm3d::scenarios {
namespace {

TrialRecord Sample() {
  TrialRecord r;
  r.done = true;
  r.variant = 3;
  r.trial = 1234567890123ull;
  r.seed = 42;
  r.ok = false;
  r.error = std::string("line one\nline two with a \0 byte", 31);
  r.summary = {{"success", true},
               {"rounds", int64_t{-1}},
               {"sim_time_s", 0.1 + 0.2},
               {"nan", std::numeric_limits<double>::quiet_NaN()},
               {"tiny", std::numeric_limits<double>::denorm_min()},
               {"grid", std::string("truncated_octahedron")},
               {"intruder_first_detect_s", std::vector<double>{1.5, -1.0, 1e300}},
               {"empty", std::vector<double>{}}};
  return r;
}

void ExpectSame(const TrialRecord& a, const TrialRecord& b) {
  EXPECT_EQ(a.done, b.done);
  EXPECT_EQ(a.variant, b.variant);
  EXPECT_EQ(a.trial, b.trial);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.ok, b.ok);
  EXPECT_EQ(a.error, b.error);
  ASSERT_EQ(a.summary.size(), b.summary.size());
  for (size_t i = 0; i < a.summary.size(); ++i) {
    EXPECT_EQ(a.summary[i].first, b.summary[i].first);
    ASSERT_EQ(a.summary[i].second.index(), b.summary[i].second.index()) << a.summary[i].first;
    if (const auto* d = std::get_if<double>(&a.summary[i].second)) {
      // bits, so NaN compares too
      EXPECT_EQ(std::bit_cast<uint64_t>(*d),
                std::bit_cast<uint64_t>(std::get<double>(b.summary[i].second)));
    } else if (!std::holds_alternative<std::vector<double>>(a.summary[i].second)) {
      EXPECT_EQ(a.summary[i].second, b.summary[i].second) << a.summary[i].first;
    } else {
      const auto& x = std::get<std::vector<double>>(a.summary[i].second);
      const auto& y = std::get<std::vector<double>>(b.summary[i].second);
      ASSERT_EQ(x.size(), y.size());
      for (size_t k = 0; k < x.size(); ++k)
        EXPECT_EQ(std::bit_cast<uint64_t>(x[k]), std::bit_cast<uint64_t>(y[k]));
    }
  }
}

TEST(TrialCodec, OneRecordComesBackBitForBit) {
  const TrialRecord r = Sample();
  ExpectSame(r, DecodeTrial(EncodeTrial(r)));
}

TEST(TrialCodec, ABatchComesBackInOrder) {
  std::vector<TrialRecord> records(3, Sample());
  records[1].trial = 7;
  records[2] = TrialRecord{};  // not done, no summary
  const std::vector<TrialRecord> back = DecodeTrials(EncodeTrials(records));
  ASSERT_EQ(back.size(), 3u);
  for (size_t i = 0; i < 3; ++i) ExpectSame(records[i], back[i]);
}

TEST(TrialCodec, RefusesTruncatedAndTrailingBytes) {
  const std::string bytes = EncodeTrial(Sample());
  for (size_t cut : {size_t{0}, size_t{1}, size_t{9}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_THROW(DecodeTrial(bytes.substr(0, cut)), std::runtime_error) << "cut at " << cut;
  }
  EXPECT_THROW(DecodeTrial(bytes + "x"), std::runtime_error);
  // a count of records far beyond what the bytes can hold
  ByteWriter w;
  w.U64(uint64_t{1} << 60);
  EXPECT_THROW(DecodeTrials(w.Take()), std::runtime_error);
}

TEST(TrialCodec, RefusesAnUnknownValueKind) {
  TrialRecord r;
  r.summary = {{"k", true}};
  std::string bytes = EncodeTrial(r);
  // the kind byte follows the key "k" (8 bytes of length, 1 of text) at the end, before the value
  bytes[bytes.size() - 2] = 9;
  EXPECT_THROW(DecodeTrial(bytes), std::runtime_error);
}

}  // namespace
}  // namespace swarm3d::scenarios
