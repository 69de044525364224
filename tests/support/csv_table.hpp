#pragma once
// The reference tables of tests/data: CSV without quoting, '#' comment lines and blank lines skipped,
// the first other line the header. Cells are looked up by column name. A file that cannot be read,
// a row of another width, an unknown column or a cell that is not wholly a number throws, so that a
// test cannot pass on a missing or misread reference.
#include <cstddef>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace seasweep::test {

class CsvTable {
 public:
  class Row {
   public:
    const std::string& text(const std::string& column) const { return cells_.at(table_->column(column)); }
    double number(const std::string& column) const {
      const std::string& cell = text(column);
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(cell, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cell.size())
        throw std::runtime_error(table_->path_ + ":" + std::to_string(line_) + ": " + column + " = '" + cell +
                                 "' is not a number");
      return v;
    }

   private:
    friend class CsvTable;
    Row(const CsvTable* table, int line, std::vector<std::string> cells)
        : table_(table), line_(line), cells_(std::move(cells)) {}
    const CsvTable* table_;
    int line_;
    std::vector<std::string> cells_;
  };

  explicit CsvTable(std::string path) : path_(std::move(path)) {
    std::ifstream in(path_);
    if (!in) throw std::runtime_error(path_ + ": cannot open the reference table");
    std::string line;
    std::vector<std::string> header;
    for (int n = 1; std::getline(in, line); ++n) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.empty() || line[0] == '#') continue;
      std::vector<std::string> cells = split(line);
      if (header.empty()) {
        header = cells;
        for (std::size_t i = 0; i < header.size(); ++i) columns_[header[i]] = i;
        continue;
      }
      if (cells.size() != header.size())
        throw std::runtime_error(path_ + ":" + std::to_string(n) + ": " + std::to_string(cells.size()) +
                                 " cells; the header has " + std::to_string(header.size()));
      rows_.push_back(Row(this, n, std::move(cells)));
    }
    if (header.empty()) throw std::runtime_error(path_ + ": no header line");
  }

  CsvTable(const CsvTable&) = delete;  // rows point back at their table
  CsvTable& operator=(const CsvTable&) = delete;

  const std::vector<Row>& rows() const { return rows_; }

 private:
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  }
  std::size_t column(const std::string& name) const {
    const auto it = columns_.find(name);
    if (it == columns_.end()) throw std::runtime_error(path_ + ": no column '" + name + "'");
    return it->second;
  }

  std::string path_;
  std::map<std::string, std::size_t> columns_;
  std::vector<Row> rows_;
};

}  // namespace seasweep::test
