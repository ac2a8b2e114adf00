// The scene of `cuik view` (docs/viewer.md): the layers read from the files the user names and,
// for a world, its shapes and the link poses of every frame (path steps, else solution boxes).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cuik {

/// What to show; every file is optional, but at least one must be given.
struct ViewRequest {
  std::string world;                   ///< `.world` (its `.param` beside it is read too)
  std::string param_file;              ///< explicit `.param` for the world
  std::vector<std::string> overrides;  ///< `KEY=VALUE` parameter overrides
  std::string boxes;                   ///< `.sol` box file
  std::string atlas;                   ///< `.atlas`
  std::string tree;                    ///< `.rrt`
  std::string path;                    ///< `_path.sol`
  std::vector<std::string> variables;  ///< the three variables projected first (by name)
};

/// The scene as the page reads it: `{title, defaults, boxes?, atlas?, tree?, path?,
/// mechanism?}` (layers: view/view_layers.h; mechanism: view/view_mechanism.h's shapes plus
/// `frames`, `frame_source` ("path", "boxes" or "rest") and `frame_items`, the step or box of
/// each frame: all of them up to 5000, else 5000 evenly spaced). Throws InputError on
/// unreadable or inconsistent input (a path or box file that does not fit the world).
nlohmann::json ViewData(const ViewRequest& request);

/// A title for the page: the first file named, without folder and extension.
std::string ViewTitle(const ViewRequest& request);

}  // namespace cuik
