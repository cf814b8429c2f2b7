#include "aprl/eval/report_document.h"

#include <fstream>
#include <sstream>

namespace aprl {
namespace {

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string MarkdownRow(const std::vector<std::string>& cells) {
  std::string row = "|";
  for (const auto& cell : cells) row += " " + cell + " |";
  return row + "\n";
}

std::string HtmlRow(const std::vector<std::string>& cells, const char* tag) {
  std::string row = "<tr>";
  for (const auto& cell : cells) row += std::string("<") + tag + ">" + EscapeHtml(cell) + "</" + tag + ">";
  return row + "</tr>\n";
}

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

}  // namespace

void ReportDocument::Heading(const std::string& text, int level) {
  Block& b = blocks_.emplace_back();
  b.kind = Block::Kind::kHeading;
  b.text = text;
  b.level = level;
}

void ReportDocument::Paragraph(const std::string& text) { blocks_.emplace_back().text = text; }

void ReportDocument::Table(const std::vector<std::string>& header,
                           const std::vector<std::vector<std::string>>& rows) {
  Block& b = blocks_.emplace_back();
  b.kind = Block::Kind::kTable;
  b.header = header;
  b.rows = rows;
}

void ReportDocument::Figure(const std::string& stem, const std::string& caption) {
  Block& b = blocks_.emplace_back();
  b.kind = Block::Kind::kFigure;
  b.text = caption;
  b.stem = stem;
}

std::string ReportDocument::ToMarkdown() const {
  std::string md;
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::kHeading:
        md += std::string(b.level, '#') + " " + b.text + "\n\n";
        break;
      case Block::Kind::kParagraph:
        md += b.text + "\n\n";
        break;
      case Block::Kind::kTable:
        md += MarkdownRow(b.header) + MarkdownRow(std::vector<std::string>(b.header.size(), "---"));
        for (const auto& row : b.rows) md += MarkdownRow(row);
        md += "\n";
        break;
      case Block::Kind::kFigure:
        md += "![" + b.text + "](" + b.stem + ".png)\n\n" + b.text + " ([SVG](" + b.stem + ".svg))\n\n";
        break;
    }
  }
  return md;
}

std::string ReportDocument::ToHtml(const std::filesystem::path& folder) const {
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>aprl report</title>\n"
      "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:collapse}"
      "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}img{max-width:100%}</style>\n"
      "</head><body>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::kHeading: {
        const std::string tag = "h" + std::to_string(b.level);
        html += "<" + tag + ">" + EscapeHtml(b.text) + "</" + tag + ">\n";
        break;
      }
      case Block::Kind::kParagraph:
        html += "<p>" + EscapeHtml(b.text) + "</p>\n";
        break;
      case Block::Kind::kTable:
        html += "<table>\n" + HtmlRow(b.header, "th");
        for (const auto& row : b.rows) html += HtmlRow(row, "td");
        html += "</table>\n";
        break;
      case Block::Kind::kFigure:
        html += "<figure><img alt=\"" + EscapeHtml(b.text) + "\" src=\"data:image/png;base64," +
                Base64(ReadBytes(folder / (b.stem + ".png"))) + "\"><figcaption>" + EscapeHtml(b.text) +
                "</figcaption></figure>\n";
        break;
    }
  }
  return html + "</body></html>\n";
}

std::string Base64(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    uint32_t word = 0;
    for (size_t k = 0; k < 3; ++k) {
      word = (word << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0);
    }
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kAlphabet[(word >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

}  // namespace aprl
