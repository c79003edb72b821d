#include "hydrolink/io/csv_file.hpp"

#include "hydrolink/io/atomic_file.hpp"
#include "hydrolink/io/output_error.hpp"

#include <cerrno>
#include <sstream>
#include <string>
#include <system_error>

namespace hydrolink::io {

std::vector<std::string> split_csv_row(const std::string &line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

CsvFile::CsvFile(const std::filesystem::path &path, std::string_view header)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw OutputError(path.string() + ": " + last_write_error());
  append(std::string(header) + "\n");
}

void CsvFile::append(std::string_view rows) {
  errno = 0;
  out_.write(rows.data(), static_cast<std::streamsize>(rows.size()));
  out_.flush();
  if (out_) {
    size_ += rows.size();
    return;
  }
  const std::string reason = last_write_error();
  out_.close();
  std::error_code ignored;
  std::filesystem::resize_file(path_, size_, ignored);
  throw OutputError(path_.string() + ": " + reason);
}

}  // namespace hydrolink::io
