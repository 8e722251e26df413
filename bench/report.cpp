#include "report.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace paprsek::bench {

Table::Table(std::string title, std::vector<std::string> columns)
    : title_(std::move(title)), columns_(std::move(columns)) {}

void Table::addRow(std::vector<std::string> cells) {
  cells.resize(columns_.size());
  rows_.push_back(std::move(cells));
}

void Table::print(std::ostream& out) const {
  std::vector<size_t> width(columns_.size());
  for (size_t c = 0; c < columns_.size(); ++c) {
    width[c] = columns_[c].size();
    for (const auto& row : rows_) width[c] = std::max(width[c], row[c].size());
  }
  auto line = [&](const std::vector<std::string>& cells) {
    for (size_t c = 0; c < cells.size(); ++c) {
      // The first column is a label (left-aligned); the rest are figures.
      std::string pad(width[c] - cells[c].size(), ' ');
      out << (c ? "  " : "") << (c ? pad + cells[c] : cells[c] + pad);
    }
    out << "\n";
  };
  out << "\n" << title_ << "\n";
  line(columns_);
  for (const auto& row : rows_) line(row);
  out.flush();
}

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string ratio(double a, double b) { return b > 0 ? fixed(a / b, 2) + "x" : "-"; }

std::string percent(double fraction) { return fixed(100 * fraction, 3) + "%"; }

Json& Report::section(const std::string& name) {
  Json& s = root_["sections"][name];
  if (s.is_null()) s = {{"records", Json::array()}, {"notes", Json::array()}};
  return s;
}

void Report::add(const std::string& sectionName, Json record) {
  section(sectionName)["records"].push_back(std::move(record));
}

void Report::note(const std::string& sectionName, const std::string& text) {
  section(sectionName)["notes"].push_back(text);
}

void Report::write(const std::filesystem::path& path) const {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
  out << root_.dump(1) << "\n";
  if (!out) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace paprsek::bench
