#include "controllers/registry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <variant>

namespace swarm3d::controllers {
namespace {

TEST(RegistryTest, FindsRendezvousWithDefaults) {
  const AlgorithmInfo* info = FindAlgorithm("rendezvous");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->name, "rendezvous");
  const ParamSet params = DefaultParams(info->params);
  EXPECT_DOUBLE_EQ(params.Number("comm_period_s"), 0.5);
  EXPECT_DOUBLE_EQ(params.Number("arrival_tolerance_m"), 0.5);
  EXPECT_DOUBLE_EQ(params.Number("meet_radius_m"), 5.0);
  const std::unique_ptr<Algorithm> alg = info->make(params, RunContext{});
  ASSERT_NE(alg, nullptr);
  EXPECT_EQ(alg->Rounds().kind, RoundRule::Kind::kPeriodic);
  EXPECT_DOUBLE_EQ(alg->Rounds().period_s, 0.5);
}

TEST(RegistryTest, UnknownNameIsNull) {
  EXPECT_EQ(FindAlgorithm("no_such_algorithm"), nullptr);
  EXPECT_EQ(FindAlgorithm(""), nullptr);
}

TEST(RegistryTest, RendezvousRejectsAPeriodBelowTheTimeStep) {
  const AlgorithmInfo* info = FindAlgorithm("rendezvous");
  ASSERT_NE(info, nullptr);
  ParamSet params = DefaultParams(info->params);
  params.Set("comm_period_s", 0.001);
  RunContext run;
  run.world.dt_s = 0.01;
  try {
    info->make(params, run);
    ADD_FAILURE() << "expected a ParamError";
  } catch (const ParamError& e) {
    EXPECT_EQ(e.key, "comm_period_s");
  }
}

// every registered algorithm: a unique name, a doc line, and defaults that match their kind,
// lie in their range, and build an algorithm
TEST(RegistryTest, EveryAlgorithmIsWellFormed) {
  std::set<std::string> names;
  for (const AlgorithmInfo& info : Algorithms()) {
    SCOPED_TRACE(info.name);
    EXPECT_TRUE(names.insert(info.name).second) << "duplicate name";
    EXPECT_FALSE(info.doc.empty());
    EXPECT_EQ(FindAlgorithm(info.name), &info);
    std::set<std::string> keys;
    for (const ParamSpec& spec : info.params) {
      SCOPED_TRACE(spec.key);
      EXPECT_TRUE(keys.insert(spec.key).second) << "duplicate key";
      const ParamValue& v = spec.default_value;
      switch (spec.kind) {
        case ParamKind::kBool: EXPECT_TRUE(std::holds_alternative<bool>(v)); break;
        case ParamKind::kInt: EXPECT_TRUE(std::holds_alternative<int64_t>(v)); break;
        case ParamKind::kNumber: {
          ASSERT_TRUE(std::holds_alternative<double>(v));
          const double d = std::get<double>(v);
          EXPECT_TRUE(spec.min_exclusive ? d > spec.min : d >= spec.min);
          EXPECT_TRUE(spec.max_exclusive ? d < spec.max : d <= spec.max);
          break;
        }
        case ParamKind::kChoice: {
          ASSERT_TRUE(std::holds_alternative<std::string>(v));
          const std::string& c = std::get<std::string>(v);
          EXPECT_NE(std::find(spec.choices.begin(), spec.choices.end(), c), spec.choices.end());
          break;
        }
        case ParamKind::kNumberList:
          EXPECT_TRUE(std::holds_alternative<std::vector<double>>(v));
          break;
      }
    }
    // the defaults build the algorithm for a default deployment
    try {
      EXPECT_NE(info.make(DefaultParams(info.params), RunContext{}), nullptr);
    } catch (const ParamError& e) {
      ADD_FAILURE() << "default " << e.key << ": " << e.what();
    }
  }
  EXPECT_TRUE(names.count("rendezvous"));
}

}  // namespace
}  // namespace swarm3d::controllers
