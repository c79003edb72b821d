// A CSV file a run appends to: created with its header line; every append() is written and
// flushed at once, so a reader (or a run killed mid-write) sees whole rows of whole frames.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace hydrolink::io {

// The cells of one row (no quoting: hydrolink's CSV files hold none); a trailing comma gives an
// empty last cell.
std::vector<std::string> split_csv_row(const std::string &line);

class CsvFile {
 public:
  // Throws OutputError ("PATH: reason") when the file cannot be written.
  CsvFile(const std::filesystem::path &path, std::string_view header);
  // Whole lines, each ending in '\n'. Throws OutputError when they cannot all be written, with
  // the file cut back to the rows before them.
  void append(std::string_view rows);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::uintmax_t size_ = 0;  // bytes of whole rows in the file
};

}  // namespace hydrolink::io
