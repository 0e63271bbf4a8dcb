#include "train/loss_log.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.h"
#include "util/atomic_file.h"

namespace pcmdm {
namespace {

TEST(LossLog, LinesRoundTripAndATornLastLineEndsTheLog) {
  const LossRecord a{1, 0.5, 1e-4, 0.25, 3.5}, b{2, 0.125, 1e-4, 0.5, 2.0};
  const std::string text = loss_csv_header() + format_loss_line(a) + format_loss_line(b) + "3,0.1";
  EXPECT_EQ(format_loss_line(a), "1,0.5,0.0001,0.250,3.5\n");
  const auto records = parse_loss_csv(text);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[1].step, 2);
  EXPECT_EQ(records[1].loss, 0.125);
  EXPECT_EQ(records[1].grad_norm, 2.0);
}

TEST(LossLog, ReadingForAResumeDropsStepsAfterTheCheckpoint) {
  const std::string dir = testing::make_temp_dir("losslog");
  std::vector<LossRecord> records;
  for (int s = 1; s <= 10; ++s) records.push_back({s, 1.0 / s, 1e-4, double(s), 1});
  write_loss_log(dir + "/loss.csv", records);
  const auto kept = read_loss_log(dir + "/loss.csv", 6);
  ASSERT_EQ(kept.size(), 6u);
  EXPECT_EQ(kept.back().step, 6);
  EXPECT_TRUE(read_loss_log(dir + "/missing.csv", 6).empty());

  plot_loss_curve(records, dir + "/loss.png", "test");
  const std::string png = read_file(dir + "/loss.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  auto be32 = [&](size_t at) {
    return (uint32_t(uint8_t(png[at])) << 24) | (uint32_t(uint8_t(png[at + 1])) << 16) |
           (uint32_t(uint8_t(png[at + 2])) << 8) | uint32_t(uint8_t(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 880u);  // IHDR width, height
  EXPECT_EQ(be32(20), 480u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pcmdm
