#include "analysis/analyze.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>

#include "analysis/analysis_report.h"
#include "base/errors.h"
#include "support/delay_systems.h"

namespace formation {
namespace {

using testing::Benchmark;
using testing::Pentagon;

std::set<std::string> Keys(const nlohmann::json& json) {
  std::set<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.insert(key);
  return keys;
}

const std::set<std::string> kKeys = {"spectral_abscissa",
                                     "theorem1_tmax_s",
                                     "theorem2_tmax_s",
                                     "wirtinger_tmax_s",
                                     "smallgain_tmax_s",
                                     "seconds",
                                     "exact_margin_s",
                                     "d",
                                     "status"};

TEST(AnalyzeTest, BenchmarkReport) {
  const AnalysisReport report = Analyze(Benchmark(), 0.5);
  EXPECT_EQ(report.status, AnalysisStatus::kCertified);
  ASSERT_TRUE(report.margin_verified.has_value());
  EXPECT_TRUE(*report.margin_verified);
  const nlohmann::json json = ToJson(report);
  EXPECT_EQ(Keys(json), kKeys);
  EXPECT_NEAR(json["exact_margin_s"].get<double>(), 6.1726, 0.001 * 6.1726);
  EXPECT_NEAR(json["theorem1_tmax_s"].get<double>(), 2.0068, 0.005 * 2.0068);
  EXPECT_NEAR(json["theorem2_tmax_s"].get<double>(), 0.9946, 0.005 * 0.9946);
  EXPECT_NEAR(json["wirtinger_tmax_s"].get<double>(), 6.059, 0.005 * 6.059);
  EXPECT_NEAR(json["spectral_abscissa"].get<double>(), -1.9, 1e-12);
  EXPECT_EQ(json["d"].get<double>(), 0.5);
  std::ostringstream table;
  PrintReport(report, table);
  EXPECT_NE(table.str().find("Theorem 1 T_max"), std::string::npos) << table.str();
  EXPECT_NE(table.str().find("status: certified"), std::string::npos) << table.str();
}

TEST(AnalyzeTest, PapersGainsAreReportedUnstable) {
  const AnalysisReport report =
      Analyze(ReducedConsensusSystem(Pentagon(), Gains{2, 2, 2.5, 4}), 0.5);
  const nlohmann::json json = ToJson(report);
  EXPECT_EQ(Keys(json), kKeys);
  EXPECT_EQ(json["status"], "unstable_without_delay");
  EXPECT_NEAR(json["spectral_abscissa"].get<double>(), 0.129, 0.001);
  EXPECT_EQ(json["theorem1_tmax_s"].get<double>(), 0.0);
  EXPECT_EQ(json["theorem2_tmax_s"].get<double>(), 0.0);
  EXPECT_EQ(json["wirtinger_tmax_s"].get<double>(), 0.0);
  EXPECT_EQ(json["exact_margin_s"].get<double>(), 0.0);
}

TEST(AnalyzeTest, SkippedConditionsAreNullAndDelayIndependentMarginIsNull) {
  AnalysisOptions options;
  options.theorem1 = options.wirtinger = false;
  // x' = -2x - x(t - tau): stable for every constant delay.
  const DelaySystem scalar{Eigen::MatrixXd::Constant(1, 1, -2.0),
                           Eigen::MatrixXd::Constant(1, 1, -1.0)};
  const nlohmann::json json = ToJson(Analyze(scalar, 0.0, options));
  EXPECT_TRUE(json["theorem1_tmax_s"].is_null());
  EXPECT_TRUE(json["wirtinger_tmax_s"].is_null());
  EXPECT_TRUE(json["exact_margin_s"].is_null());
  EXPECT_GT(json["theorem2_tmax_s"].get<double>(), 0.0);
}

TEST(AnalyzeTest, RejectsBadInput) {
  EXPECT_THROW(Analyze(Benchmark(), 1.0), InputError);
  EXPECT_THROW(Analyze(Benchmark(), -0.1), InputError);
  DelaySystem mismatched = Benchmark();
  mismatched.B = Eigen::MatrixXd::Zero(3, 3);
  EXPECT_THROW(Analyze(mismatched, 0.0), InputError);
}

}  // namespace
}  // namespace formation
