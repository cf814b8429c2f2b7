// A run's metrics.csv read back by column name (the sweep's status and the report). Cells that are empty,
// "nan" or not numbers read as NaN.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aprl {

class MetricsTable {
 public:
  // Reads `path`; throws InputError naming the file when it cannot be read or has no header.
  static MetricsTable Read(const std::filesystem::path& path);

  // Whether the file has the column (older run layouts lack some).
  bool Has(const std::string& column) const;
  // One value per row; InputError naming the file and column when the column is missing.
  std::vector<double> Column(const std::string& column) const;
  size_t rows() const { return rows_.size(); }
  // The value in the last row, or nullopt when there are no rows or no such column.
  std::optional<double> Last(const std::string& column) const;
  // One line per row that was skipped because its cells do not match the header ("<file> line <n>: ...").
  // A last row cut short by a crash (no final newline) is dropped without a note: the run rewrites it.
  const std::vector<std::string>& skipped() const { return skipped_; }

 private:
  std::optional<size_t> Index(const std::string& column) const;

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> rows_;
  std::vector<std::string> skipped_;
};

}  // namespace aprl
