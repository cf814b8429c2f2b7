#include "aprl/train/metrics_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "aprl/core/error.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path FreshPath() {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::path(testing::TempDir()) / "metrics_writer_test" /
                       (std::string(info->test_suite_name()) + "." + info->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir / "metrics.csv";
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

double Parse(const std::string& cell) {
  double value = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  EXPECT_TRUE(ec == std::errc() && end == cell.data() + cell.size()) << "cell '" << cell << "'";
  return value;
}

std::string ErrorOpening(const fs::path& path, std::vector<std::string> columns) {
  try {
    MetricsWriter writer(path, std::move(columns));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MetricsWriterTest, WritesHeaderAndRows) {
  const fs::path path = FreshPath();
  {
    MetricsWriter writer(path, {"step", "return", "soft_limit"});
    EXPECT_EQ(ReadText(path), "step,return,soft_limit\n");  // the header is on disk before any row
    writer.Write({1000, -2.5, 0.35});
    EXPECT_EQ(ReadText(path), "step,return,soft_limit\n1000,-2.5,0.35\n");  // flushed at once
    writer.Write({2000, 0.1, std::nan("")});
  }
  EXPECT_EQ(ReadText(path), "step,return,soft_limit\n1000,-2.5,0.35\n2000,0.1,nan\n");
  MetricsWriter writer(path, {"step", "return", "soft_limit"});
  EXPECT_THROW(writer.Write({1, 2}), std::invalid_argument);
}

TEST(MetricsWriterTest, IntegersHaveNoDecimalPoint) {
  EXPECT_EQ(FormatMetric(0.0), "0");
  EXPECT_EQ(FormatMetric(-0.0), "0");
  EXPECT_EQ(FormatMetric(3.0), "3");
  EXPECT_EQ(FormatMetric(-7.0), "-7");
  EXPECT_EQ(FormatMetric(30000.0), "30000");
  EXPECT_EQ(FormatMetric(1e15), "1000000000000000");
  EXPECT_EQ(FormatMetric(9007199254740991.0), "9007199254740991");  // 2^53 - 1
  EXPECT_EQ(FormatMetric(0.5), "0.5");
  EXPECT_EQ(FormatMetric(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatMetric(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatMetric(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(MetricsWriterTest, ValuesReadBackExactly) {
  std::vector<double> values = {0.1,
                                1.0 / 3.0,
                                -2.0 / 3.0,
                                1e-300,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                9007199254740992.0,  // 2^53: past the exact-integer range
                                9007199254740994.0,
                                1e21,
                                123456.789,
                                std::nextafter(1.0, 2.0),
                                std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN()};
  // Random bit patterns reach every exponent and mantissa; a fixed seed keeps the test deterministic.
  std::mt19937_64 random(20240611);
  while (values.size() < 1000) {
    const double v = std::bit_cast<double>(random());
    if (std::isfinite(v)) values.push_back(v);
  }
  std::vector<std::string> columns;
  for (size_t i = 0; i < values.size(); ++i) columns.push_back("c" + std::to_string(i));

  const fs::path path = FreshPath();
  {
    MetricsWriter writer(path, columns);
    writer.Write(values);
  }
  std::istringstream text(ReadText(path));
  std::string header, row;
  std::getline(text, header);
  std::getline(text, row);
  std::istringstream cells(row);
  std::string cell;
  for (size_t i = 0; i < values.size(); ++i) {
    ASSERT_TRUE(std::getline(cells, cell, ',')) << "row ends before column " << i;
    const double back = Parse(cell);
    if (std::isnan(values[i])) {
      EXPECT_TRUE(std::isnan(back)) << cell;
    } else {
      EXPECT_EQ(std::bit_cast<uint64_t>(back), std::bit_cast<uint64_t>(values[i])) << cell;
    }
  }
  EXPECT_FALSE(std::getline(cells, cell, ','));
}

TEST(MetricsWriterTest, ReopeningAppendsUnderTheSameHeader) {
  const fs::path path = FreshPath();
  MetricsWriter(path, {"step", "loss"}).Write({1, 0.25});
  MetricsWriter(path, {"step", "loss"}).Write({2, 0.125});
  EXPECT_EQ(ReadText(path), "step,loss\n1,0.25\n2,0.125\n");
}

TEST(MetricsWriterTest, DifferentHeaderIsRefused) {
  const fs::path path = FreshPath();
  MetricsWriter(path, {"step", "loss", "return"}).Write({1, 2, 3});
  const std::string renamed = ErrorOpening(path, {"step", "critic_loss", "return"});
  EXPECT_THAT(renamed, HasSubstr(path.string()));
  EXPECT_THAT(renamed, HasSubstr("column 2 is 'loss' where this run writes 'critic_loss'"));
  EXPECT_THAT(ErrorOpening(path, {"step", "loss", "return", "falls"}),
              HasSubstr("column 4 is missing where this run writes 'falls'"));
  EXPECT_THAT(ErrorOpening(path, {"step", "loss"}),
              HasSubstr("column 3 is 'return' where this run writes no column"));
  EXPECT_EQ(ReadText(path), "step,loss,return\n1,2,3\n");  // untouched
}

TEST(MetricsWriterTest, PartialLastRowIsDroppedBeforeAppending) {
  const fs::path path = FreshPath();
  WriteText(path, "step,loss\n1,0.5\n2,0.2");  // a crash in the middle of a row
  MetricsWriter(path, {"step", "loss"}).Write({3, 0.1});
  EXPECT_EQ(ReadText(path), "step,loss\n1,0.5\n3,0.1\n");

  WriteText(path, "step,lo");  // a crash in the middle of the header
  MetricsWriter(path, {"step", "loss"}).Write({1, 0.5});
  EXPECT_EQ(ReadText(path), "step,loss\n1,0.5\n");
}

TEST(MetricsWriterTest, EmptyFileGetsTheHeader) {
  const fs::path path = FreshPath();
  WriteText(path, "");
  MetricsWriter(path, {"step"}).Write({7});
  EXPECT_EQ(ReadText(path), "step\n7\n");
}

TEST(MetricsWriterTest, TruncateAfterKeepsRowsUpToTheStep) {
  const fs::path path = FreshPath();
  {
    MetricsWriter writer(path, {"step", "return"});
    for (int step = 1000; step <= 5000; step += 1000) writer.Write({double(step), step / 3.0});
  }
  const std::string before = ReadText(path);
  MetricsWriter::TruncateAfter(path, 3000);
  const std::string expected = "step,return\n1000," + FormatMetric(1000 / 3.0) + "\n2000," +
                               FormatMetric(2000 / 3.0) + "\n3000,1000\n";
  EXPECT_EQ(ReadText(path), expected);
  MetricsWriter::TruncateAfter(path, 3500);  // nothing past the step: unchanged
  EXPECT_EQ(ReadText(path), expected);
  MetricsWriter::TruncateAfter(path, 0);
  EXPECT_EQ(ReadText(path), "step,return\n");
  EXPECT_NE(before, expected);
  // A resumed run appends after the cut.
  MetricsWriter(path, {"step", "return"}).Write({1000, 1});
  EXPECT_EQ(ReadText(path), "step,return\n1000,1\n");
}

TEST(MetricsWriterTest, TruncateAfterDropsAPartialRow) {
  const fs::path path = FreshPath();
  WriteText(path, "step,loss\n100,1\n200,2\n3");  // "3" would pass for step 3 were it kept
  MetricsWriter::TruncateAfter(path, 1000);
  EXPECT_EQ(ReadText(path), "step,loss\n100,1\n200,2\n");
}

TEST(MetricsWriterTest, TruncateAfterOnMissingFileDoesNothing) {
  const fs::path path = FreshPath();
  MetricsWriter::TruncateAfter(path, 10);
  EXPECT_FALSE(fs::exists(path));
}

TEST(MetricsWriterTest, TruncateAfterRefusesARowWithoutAStep) {
  const fs::path path = FreshPath();
  WriteText(path, "step,loss\n100,1\noops,2\n");
  try {
    MetricsWriter::TruncateAfter(path, 50);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + " line 3: first column 'oops'"));
  }
  EXPECT_EQ(ReadText(path), "step,loss\n100,1\noops,2\n");
}

TEST(ProgressLineTest, PlainLinesWhenNotATerminal) {
  testing::internal::CaptureStderr();
  ProgressLine progress(false);
  progress.Show("step 1000 return 3.5");
  progress.Show("step 2000");
  progress.Finish();
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "step 1000 return 3.5\nstep 2000\n");
}

TEST(ProgressLineTest, TerminalLineIsOverwrittenAndEndedOnce) {
  testing::internal::CaptureStderr();
  ProgressLine progress(true);
  progress.Show("step 1000 return 3.5");
  progress.Show("step 2000");
  progress.Show("σ ±");  // three columns, five bytes
  progress.Finish();
  progress.Finish();
  EXPECT_EQ(
      testing::internal::GetCapturedStderr(),
      "\rstep 1000 return 3.5\rstep 2000" + std::string(11, ' ') + "\rσ ±" + std::string(6, ' ') + "\n");
}

TEST(ProgressLineTest, FinishWithoutALineWritesNothing) {
  testing::internal::CaptureStderr();
  ProgressLine(true).Finish();
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(MetricsWriterTest, HasColumnsComparesTheWholeHeader) {
  const fs::path path = FreshPath();
  EXPECT_FALSE(MetricsWriter::HasColumns(path, {"step", "falls"}));  // no file
  { MetricsWriter writer(path, {"step", "falls"}); }
  EXPECT_TRUE(MetricsWriter::HasColumns(path, {"step", "falls"}));
  EXPECT_FALSE(MetricsWriter::HasColumns(path, {"step"}));
  EXPECT_FALSE(MetricsWriter::HasColumns(path, {"step", "falls", "shrinks"}));
  EXPECT_FALSE(MetricsWriter::HasColumns(path, {"step", "episodes"}));
}

}  // namespace
}  // namespace aprl
