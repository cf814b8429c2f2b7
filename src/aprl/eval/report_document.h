// A report as a list of blocks (headings, paragraphs, tables, figures), rendered once as Markdown and once
// as a self-contained HTML page, so both always say the same.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aprl {

class ReportDocument {
 public:
  void Heading(const std::string& text, int level = 2);
  void Paragraph(const std::string& text);
  void Table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  // A figure stem in the report folder: <stem>.png is shown (embedded in the HTML), <stem>.svg linked.
  void Figure(const std::string& stem, const std::string& caption);

  std::string ToMarkdown() const;
  // `folder` holds the figures' PNG files, read to embed them.
  std::string ToHtml(const std::filesystem::path& folder) const;

 private:
  struct Block {
    enum class Kind { kHeading, kParagraph, kTable, kFigure } kind = Kind::kParagraph;
    std::string text;  // heading, paragraph, figure caption
    int level = 2;
    std::string stem;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
  };
  std::vector<Block> blocks_;
};

// Base64 of `bytes` (RFC 4648, with padding), for data: URLs.
std::string Base64(const std::string& bytes);

}  // namespace aprl
