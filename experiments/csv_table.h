#pragma once
/// @file A small CSV table: a header, rows of cells, written with RFC 4180 quoting.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <ostream>
#include <string>
#include <vector>

namespace rcrs::experiments {

/// A table of string cells with a fixed header; every row must have as many cells as the header.
class CsvTable {
 public:
  /// A table with these column names.
  explicit CsvTable(std::vector<std::string> header);

  /// Appends a row; throws std::invalid_argument when the cell count differs from the header's.
  void add_row(std::vector<std::string> cells);
  /// The column names.
  const std::vector<std::string>& header() const { return header_; }
  /// The rows so far.
  const std::vector<std::vector<std::string>>& rows() const { return rows_; }

  /// Writes header and rows to a stream.
  void write(std::ostream& out) const;
  /// Writes to a file (creating parent folders); throws std::runtime_error naming the file on failure.
  void write_file(const std::filesystem::path& path) const;

  /// A double formatted with `digits` significant digits (shortest round-trip when digits == 0).
  static std::string cell(double value, int digits = 6);
  /// An integer cell.
  static std::string cell(long long value);

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// Parses CSV text (as written by CsvTable: quoted cells, no embedded newlines) into rows of cells, header
/// first.
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

}  // namespace rcrs::experiments
