#pragma once
// What a run reports: plain text tables on stdout, and one JSON document
// (machine, options, records per section) that make_benchmarks_md.py
// turns into docs/BENCHMARKS.md.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace paprsek::bench {

using Json = nlohmann::ordered_json;

/// A text table with aligned columns, printed once complete.
class Table {
 public:
  Table(std::string title, std::vector<std::string> columns);
  void addRow(std::vector<std::string> cells);
  void print(std::ostream& out) const;
  bool empty() const { return rows_.empty(); }

 private:
  std::string title_;
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

/// `value` with `decimals` digits after the point.
std::string fixed(double value, int decimals);
/// "a/b" as "0.85x"; "-" when b is not positive.
std::string ratio(double a, double b);
std::string percent(double fraction);

class Report {
 public:
  void setMachine(Json machine) { root_["machine"] = std::move(machine); }
  void setOptions(Json options) { root_["options"] = std::move(options); }
  /// Appends one measurement to a section's records.
  void add(const std::string& section, Json record);
  /// A remark shown with the section (a skipped case, a failed check).
  void note(const std::string& section, const std::string& text);
  void write(const std::filesystem::path& path) const;

 private:
  Json& section(const std::string& name);
  Json root_ = Json::object();
};

}  // namespace paprsek::bench
