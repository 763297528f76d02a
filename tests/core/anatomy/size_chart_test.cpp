#include "core/anatomy/size_chart.h"

#include "core/util/error.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace stylevo {
namespace {

TEST(SizeChart, DefaultChartGradesThePresetOneStepASize) {
  for (BodyPreset preset : {BodyPreset::Male, BodyPreset::Female}) {
    const SizeChart chart = defaultSizeChart(preset);
    ASSERT_EQ(chart.sizes.size(), 4u);
    EXPECT_EQ(chart.sizes[0].name, "S");
    EXPECT_EQ(chart.sizes[3].name, "XL");
    const BodyMeasurements m = presetMeasurements(preset);
    const BodyMeasurements& M = chart.sizes[1].measurements;
    for (const MeasurementName& n : measurementNames()) EXPECT_DOUBLE_EQ(M.*n.member, m.*n.member) << n.name;
    // Every measurement grows from S to XL, by the same step each size.
    for (const MeasurementName& n : measurementNames()) {
      const double step = chart.sizes[1].measurements.*n.member - chart.sizes[0].measurements.*n.member;
      EXPECT_GT(step, 0.0) << n.name;
      for (size_t i = 1; i + 1 < chart.sizes.size(); ++i)
        EXPECT_NEAR(chart.sizes[i + 1].measurements.*n.member - chart.sizes[i].measurements.*n.member, step, 1e-9);
    }
    EXPECT_DOUBLE_EQ(chart.sizes[2].measurements.chest - M.chest, 5.0);
    for (const SizeChart::Size& s : chart.sizes) EXPECT_NO_THROW(validateMeasurements(s.measurements));
  }
}

TEST(SizeChart, JsonRoundTripAndBadFilesNamed) {
  const SizeChart chart = defaultSizeChart(BodyPreset::Female);
  const SizeChart again = sizeChartFromJson(sizeChartToJson(chart), "chart");
  EXPECT_EQ(again.preset, BodyPreset::Female);
  ASSERT_EQ(again.sizes.size(), chart.sizes.size());
  for (size_t i = 0; i < chart.sizes.size(); ++i) {
    EXPECT_EQ(again.sizes[i].name, chart.sizes[i].name);
    for (const MeasurementName& n : measurementNames())
      EXPECT_DOUBLE_EQ(again.sizes[i].measurements.*n.member, chart.sizes[i].measurements.*n.member);
  }
  auto fault = [](const std::string& text) {
    try {
      sizeChartFromJson(text, "my_chart.json");
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("my_chart.json"), std::string::npos) << e.what();
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(fault("{not json").find("not JSON"), std::string::npos);
  EXPECT_NE(fault(R"({"format": "stylevo-design"})").find("not a stylevo size chart"), std::string::npos);
  std::string text = sizeChartToJson(chart);
  EXPECT_NE(fault(text.replace(text.find("\"version\": 1"), 12, "\"version\": 7")).find("version"), std::string::npos);
  text = sizeChartToJson(chart);
  const size_t h = text.find("\"height\"");
  EXPECT_NE(fault(text.substr(0, h) + "\"height\": 400.0," + text.substr(text.find('\n', h) + 1)).find("size S"),
            std::string::npos);
  text = sizeChartToJson(chart);
  EXPECT_NE(fault(text.replace(text.find("\"M\""), 3, "\"S\"")).find("given twice"), std::string::npos);
  EXPECT_NE(fault(R"({"format": "stylevo-size-chart", "version": 1, "preset": "male", "sizes": []})").find("non-empty"),
            std::string::npos);
  EXPECT_THROW(readSizeChart("/nonexistent/chart.json"), InputError);
  // Written atomically and read back.
  const std::string path = (std::filesystem::temp_directory_path() / "stylevo_size_chart_test.json").string();
  writeSizeChart(path, chart);
  EXPECT_EQ(readSizeChart(path).sizes.size(), 4u);
  std::remove(path.c_str());
}

} // namespace
} // namespace stylevo
