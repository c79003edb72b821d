#include "hydrolink/view/replay.hpp"

#include "hydrolink/io/csv_file.hpp"
#include "hydrolink/io/frames_csv.hpp"
#include "hydrolink/io/vtk_read.hpp"
#include "hydrolink/view/frame_message.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <fstream>

namespace hydrolink::view {
namespace {

// The rows of the first time in a table of DIR whose rows start with the time (bodies.csv,
// solids.csv), header left out; none without the file.
std::vector<std::vector<std::string>> first_time_rows(const std::filesystem::path &file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::vector<std::string> c = io::split_csv_row(line);
    if (c.size() < 2 || (!rows.empty() && c[0] != rows.front()[0])) break;
    rows.push_back(std::move(c));
  }
  return rows;
}

// The moving links, "model::link", in bodies.csv's order (none without the file: the world has
// no moving link); the solids' names in solids.csv's order, their index's.
nlohmann::json link_names(const std::filesystem::path &dir) {
  nlohmann::json names = nlohmann::json::array();
  for (const auto &c : first_time_rows(dir / "bodies.csv"))
    if (c.size() >= 3) names.push_back(c[1] + "::" + c[2]);
  return names;
}

nlohmann::json solid_names(const std::filesystem::path &dir) {
  nlohmann::json names = nlohmann::json::array();
  for (const auto &c : first_time_rows(dir / "solids.csv")) names.push_back(c[1]);
  return names;
}

}  // namespace

std::map<std::string, Handler> replay_routes(const std::filesystem::path &dir) {
  io::read_frame_index(dir);  // refuse a directory that is not a run's output now
  std::map<std::string, Handler> routes;
  const Response info{
      200, "application/json",
      nlohmann::json{{"live", false}, {"links", link_names(dir)}, {"solids", solid_names(dir)}}
          .dump()};
  routes["/api/info"] = [info](const std::string &) { return info; };
  routes["/api/frames"] = [dir](const std::string &) {
    nlohmann::json frames = nlohmann::json::array();
    for (const io::FrameRow &row : io::read_frame_index(dir))
      frames.push_back({{"frame", row.frame}, {"time", row.time}, {"particles", row.particles}});
    return Response{200, "application/json", nlohmann::json{{"frames", frames}}.dump()};
  };
  routes["/api/frame/"] = [dir](const std::string &rest) {
    int frame = -1;
    const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), frame);
    if (error != std::errc() || end != rest.data() + rest.size())
      return Response{404, "text/plain", "no such frame\n"};
    for (const io::FrameRow &row : io::read_frame_index(dir))
      if (row.frame == frame) {
        const io::OutputFrame f = io::read_output_frame(dir, row);
        return Response{200, "application/octet-stream",
                        encode_frame(row.time, f.particle_radius, f.fluid, f.surfaces, f.solids)};
      }
    return Response{404, "text/plain", "no such frame\n"};
  };
  return routes;
}

}  // namespace hydrolink::view
