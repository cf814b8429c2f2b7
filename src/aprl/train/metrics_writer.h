// The run's metrics: one CSV row per logging interval (metrics.csv, readable by pandas and spreadsheets),
// with a fixed header, appended and flushed row by row so a crash loses at most the current interval.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace aprl {

// One CSV cell: the shortest text that reads back as exactly `value`; integers (below 2^53 in magnitude)
// without a decimal point, NaN as "nan", infinities as "inf" and "-inf".
std::string FormatMetric(double value);

class MetricsWriter {
 public:
  // Opens `path` for appending; writes `columns` as the header when the file is new or empty, and checks
  // that an existing header is the same (InputError naming the file otherwise). A last row cut short by a
  // crash (no final newline) is dropped first, so the next row starts on a line of its own.
  MetricsWriter(const std::filesystem::path& path, std::vector<std::string> columns);

  // Appends one row (as many values as columns; integers are printed without a decimal point).
  void Write(const std::vector<double>& values);
  // Cuts the file back to the header and the rows whose first column (the step) is <= step: a resumed run
  // rewrites the rows after its checkpoint. A missing file is left missing. The file is replaced, so call
  // this before constructing the writer that appends to it.
  static void TruncateAfter(const std::filesystem::path& path, int64_t step);
  // Whether the file at `path` exists and its header is exactly `columns` (a writer for them would append).
  static bool HasColumns(const std::filesystem::path& path, const std::vector<std::string>& columns);

  const std::vector<std::string>& columns() const { return columns_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

// One line of progress: a carriage-return-updated line on a terminal, plain lines otherwise.
class ProgressLine {
 public:
  explicit ProgressLine(bool terminal);
  // Shows `text` (replacing the previous line on a terminal).
  void Show(const std::string& text);
  // Ends the updating line so the next output starts on a new line.
  void Finish();

 private:
  bool terminal_;
  bool open_ = false;
  size_t width_ = 0;  // characters shown on the open line, to blank out with the next one
};

}  // namespace aprl
