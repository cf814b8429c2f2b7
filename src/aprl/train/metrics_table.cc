#include "aprl/train/metrics_table.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "aprl/core/error.h"

namespace aprl {
namespace {

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

double ParseCell(const std::string& cell) {
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  return (end == cell.c_str()) ? std::nan("") : value;
}

}  // namespace

MetricsTable MetricsTable::Read(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read " + path.string());
  MetricsTable table;
  table.path_ = path;
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw InputError(path.string() + " has no header row");
  table.columns_ = SplitCsvLine(line);
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> cells = SplitCsvLine(line);
    if (cells.size() != table.columns_.size()) {
      // Only the file's last line may be a row a crash cut short; anywhere else the file was damaged.
      if (!in.eof()) {
        table.skipped_.push_back(path.string() + " line " + std::to_string(number) + ": " +
                                 std::to_string(cells.size()) + " cells where the header has " +
                                 std::to_string(table.columns_.size()) + "; the row was skipped");
      }
      continue;
    }
    std::vector<double> row;
    for (const auto& cell : cells) row.push_back(ParseCell(cell));
    table.rows_.push_back(std::move(row));
  }
  return table;
}

std::optional<size_t> MetricsTable::Index(const std::string& column) const {
  for (size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == column) return i;
  }
  return std::nullopt;
}

bool MetricsTable::Has(const std::string& column) const { return Index(column).has_value(); }

std::vector<double> MetricsTable::Column(const std::string& column) const {
  const auto index = Index(column);
  if (!index) throw InputError(path_.string() + " has no column '" + column + "'");
  std::vector<double> values;
  for (const auto& row : rows_) values.push_back(row[*index]);
  return values;
}

std::optional<double> MetricsTable::Last(const std::string& column) const {
  const auto index = Index(column);
  if (!index || rows_.empty()) return std::nullopt;
  return rows_.back()[*index];
}

}  // namespace aprl
