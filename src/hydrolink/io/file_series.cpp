#include "hydrolink/io/file_series.hpp"

#include "hydrolink/io/atomic_file.hpp"

#include <nlohmann/json.hpp>

namespace hydrolink::io {

void FileSeries::add(const std::string &file, double time) {
  files_.emplace_back(file, time);
  nlohmann::ordered_json j;
  j["file-series-version"] = "1.0";
  j["files"] = nlohmann::ordered_json::array();
  for (const auto &[name, t] : files_) j["files"].push_back({{"name", name}, {"time", t}});
  write_atomically(path_, [&](std::ostream &out) { out << j.dump(1) << "\n"; });
}

}  // namespace hydrolink::io
