#include "aprl/train/metrics_writer.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "aprl/core/atomic_file.h"
#include "aprl/core/error.h"

namespace aprl {
namespace {

namespace fs = std::filesystem;

// Doubles hold every integer below this exactly; past it a value printed as an integer could read back
// as a neighbour.
constexpr double kExactIntegerLimit = 9007199254740992.0;  // 2^53

std::string ErrorText(int error_number) { return std::generic_category().message(error_number); }

std::vector<std::string> SplitCells(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();  // a file saved by a Windows editor
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

// The offset just past the last '\n' in a file of `size` bytes (0 when there is none), read from the end
// because a long run's file is large and only its tail matters.
uint64_t EndOfLastLine(std::ifstream& in, uint64_t size) {
  char block[4096];
  uint64_t end = size;
  while (end > 0) {
    const uint64_t n = std::min<uint64_t>(end, sizeof(block));
    in.seekg(static_cast<std::streamoff>(end - n));
    in.read(block, static_cast<std::streamsize>(n));
    if (!in) return size;  // unreadable: leave the file alone and let the header check speak
    for (uint64_t i = n; i > 0; --i) {
      if (block[i - 1] == '\n') return end - n + i;
    }
    end -= n;
  }
  return 0;
}

}  // namespace

std::string FormatMetric(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::to_chars_result result;
  if (value == std::trunc(value) && std::fabs(value) < kExactIntegerLimit) {
    result = std::to_chars(text, text + sizeof(text), static_cast<int64_t>(value));
  } else {
    result = std::to_chars(text, text + sizeof(text), value);  // shortest text that round-trips
  }
  return std::string(text, result.ptr);
}

MetricsWriter::MetricsWriter(const fs::path& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("MetricsWriter: no columns for " + path_.string());
  std::string header;
  for (const std::string& column : columns_) {
    if (column.empty() || column.find_first_of(",\"\r\n") != std::string::npos) {
      throw std::invalid_argument("MetricsWriter: column name \"" + column +
                                  "\" is empty or needs CSV quoting");
    }
    header += (header.empty() ? "" : ",") + column;
  }

  std::error_code ec;
  uint64_t size = 0;
  if (fs::exists(path_, ec)) {
    size = fs::file_size(path_, ec);
    if (ec) throw std::runtime_error("cannot read " + path_.string() + ": " + ec.message());
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path_.string() + ": " + ErrorText(errno));
    // A crash can cut the last row short; appending after it would glue two rows together.
    const uint64_t complete = EndOfLastLine(in, size);
    if (complete < size) {
      in.close();
      fs::resize_file(path_, complete, ec);
      if (ec) {
        throw std::runtime_error("cannot drop the partial last row of " + path_.string() + ": " +
                                 ec.message());
      }
      size = complete;
      in.open(path_, std::ios::binary);
    }
    if (size > 0) {
      in.clear();
      in.seekg(0);
      std::string line;
      std::getline(in, line);
      const std::vector<std::string> found = SplitCells(line);
      for (size_t i = 0; i < std::max(found.size(), columns_.size()); ++i) {
        const std::string have = i < found.size() ? "'" + found[i] + "'" : "missing";
        const std::string want = i < columns_.size() ? "'" + columns_[i] + "'" : "no column";
        if (have == want) continue;
        throw InputError(
            path_.string() + ": header column " + std::to_string(i + 1) + " is " + have +
            " where this run writes " + want +
            "; the file belongs to a different run layout, so use a new run folder or move it away");
      }
    }
  }
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_)
    throw std::runtime_error("cannot open " + path_.string() + " for appending: " + ErrorText(errno));
  if (size == 0) {
    out_ << header << '\n';
    out_.flush();
    if (!out_) throw std::runtime_error("cannot write " + path_.string() + ": " + ErrorText(errno));
  }
}

bool MetricsWriter::HasColumns(const fs::path& path, const std::vector<std::string>& columns) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  return in && std::getline(in, line) && SplitCells(line) == columns;
}

void MetricsWriter::Write(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("MetricsWriter::Write: " + std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns of " + path_.string());
  }
  std::string line;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line += ',';
    line += FormatMetric(values[i]);
  }
  line += '\n';
  // One write per row, flushed at once, so a crash loses at most the row being written.
  out_.write(line.data(), static_cast<std::streamsize>(line.size()));
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write " + path_.string() + ": " + ErrorText(errno));
}

void MetricsWriter::TruncateAfter(const fs::path& path, int64_t step) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string() + ": " + ErrorText(errno));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  std::string kept;
  kept.reserve(text.size());
  size_t start = 0;
  size_t line_number = 0;
  // Only lines ending in '\n' count: a row cut short by a crash could still parse as a small step.
  for (size_t end = text.find('\n'); end != std::string::npos;
       start = end + 1, end = text.find('\n', start)) {
    ++line_number;
    const std::string_view line(text.data() + start, end - start + 1);
    if (line_number == 1) {
      kept += line;
      continue;
    }
    const size_t comma = line.find_first_of(",\r\n");
    const std::string_view first = line.substr(0, comma);
    if (first.empty()) continue;  // a blank line carries nothing
    double row_step = 0;
    const auto [ptr, parse_error] = std::from_chars(first.data(), first.data() + first.size(), row_step);
    if (parse_error != std::errc() || ptr != first.data() + first.size()) {
      throw InputError(path.string() + " line " + std::to_string(line_number) + ": first column '" +
                       std::string(first) + "' is not a step number; fix or remove that line");
    }
    if (row_step <= static_cast<double>(step)) kept += line;
  }
  if (kept == text) return;  // nothing to cut: spare the rewrite
  WriteFileAtomically(path, kept);
}

ProgressLine::ProgressLine(bool terminal) : terminal_(terminal) {}

void ProgressLine::Show(const std::string& text) {
  std::string line;
  if (terminal_) {
    // Columns on screen: count UTF-8 lead bytes, not bytes, so "±" blanks one column rather than two.
    const size_t width = static_cast<size_t>(std::count_if(
        text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
    line = "\r" + text + std::string(width_ > width ? width_ - width : 0, ' ');
    width_ = width;
    open_ = true;
  } else {
    line = text + "\n";
  }
  std::fwrite(line.data(), 1, line.size(), stderr);
  std::fflush(stderr);
}

void ProgressLine::Finish() {
  if (!open_) return;
  std::fputc('\n', stderr);
  std::fflush(stderr);
  open_ = false;
  width_ = 0;
}

}  // namespace aprl
