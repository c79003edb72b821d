// `hydrolink view DIR`: a run's output for the viewer's page. /api/info says it is a replay and
// names the moving links (from bodies.csv); /api/frames is the frame index
// (JSON: frame, time and particles of each row of frames.csv); /api/frame/K is frame K (numbered
// as in frames.csv) in the layout of frame_message.hpp. Files are read when asked for, so a run
// still writing can be watched up to its last frame.
#pragma once

#include "hydrolink/view/http_server.hpp"

#include <filesystem>
#include <map>
#include <string>

namespace hydrolink::view {

// Throws InputError when DIR holds no frames.csv.
std::map<std::string, Handler> replay_routes(const std::filesystem::path &dir);

}  // namespace hydrolink::view
