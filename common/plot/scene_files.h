// Writing a Scene to the file its extension names: meshes (.ply, .obj, .off, .glb), Geomview
// (.gcl) or a 2-D view of the first two axes (.svg, .png).
#pragma once

#include <optional>
#include <string>

#include "plot/figure_render.h"
#include "plot/mesh.h"
#include "plot/scene.h"
#include "plot/scene_view.h"

namespace cuik::plot {

/// What the writers need besides the scene.
struct SceneFileOptions {
  std::string name;                ///< object names (the input's base name)
  std::string command_line;        ///< echoed in headers
  MeshOptions mesh;                ///< tube radius, minimal box side
  ImageSize image;                 ///< for .svg and .png
  std::optional<ViewAngles> view;  ///< .svg/.png: a 3-D view from these angles (else X, Y only)
};

/// The extensions WriteScene accepts, for help texts.
inline constexpr const char* kSceneExtensions =
    ".ply, .obj, .off, .gcl, .glb (or .svg, .png: 2-D view of X, Y)";

/// Writes scene to path; throws InputError for an unknown extension or an unwritable file.
/// Returns a one-line description of what was written (e.g. "120 vertices, 90 faces").
std::string WriteScene(const Scene& scene, const std::string& path,
                       const SceneFileOptions& options);

}  // namespace cuik::plot
