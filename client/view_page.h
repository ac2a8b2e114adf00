// The self-contained HTML page of `cuik view`: the template with three.js, the viewer's script
// and the scene data (JSON) filled in.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace cuik {

/// The whole page for data (the scene of view_data.h) under title. Needs no network or file to
/// open: everything is inline.
std::string ViewerPage(const nlohmann::json& data, const std::string& title);

/// The scene data embedded in a page written by ViewerPage (for tests and tools). Throws
/// std::invalid_argument when page holds none.
nlohmann::json EmbeddedViewData(const std::string& page);

}  // namespace cuik
