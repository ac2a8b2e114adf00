#include "plot/scene_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "diag/diagnostic.h"
#include "io/file_text.h"
#include "plot/gcl_writer.h"
#include "plot/glb_writer.h"
#include "plot/mesh_writers.h"

namespace cuik::plot {
namespace {

std::string Extension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

std::string WriteScene(const Scene& scene, const std::string& path, const SceneFileOptions& o) {
  const std::string ext = Extension(path);
  const std::string primitives =
      fmt::format("{} boxes, {} polygons, {} polylines", scene.cuboids.size(),
                  scene.polygons.size(), scene.polylines.size());
  if (ext == "gcl") {
    WriteTextFileAtomically(path, GclText(scene, o.name, o.command_line));
    return primitives;
  }
  if (ext == "svg" || ext == "png") {
    if (o.view) {
      WriteFigure(SceneView(scene, *o.view, o.mesh, o.name), o.image, path);
      return primitives + fmt::format(" (3-D view from azimuth {:g}, elevation {:g})",
                                      o.view->azimuth, o.view->elevation);
    }
    WriteFigure(SceneFigure(scene, o.name), o.image, path);
    return primitives + " (2-D view of the first two variables)";
  }
  if (ext != "ply" && ext != "obj" && ext != "off" && ext != "glb")
    throw InputError({path, 0, 0},
                     std::string("unknown output type (use ") + kSceneExtensions + ")");
  const Mesh mesh = MeshFromScene(scene, o.mesh);
  const std::string comment = fmt::format("{} (axes {}, {}, {})", o.command_line, scene.axes[0],
                                          scene.axes[1], scene.axes[2]);
  if (ext == "ply") WriteTextFileAtomically(path, PlyText(mesh, comment));
  if (ext == "obj") WriteTextFileAtomically(path, ObjText(mesh, comment));
  if (ext == "off") WriteTextFileAtomically(path, OffText(mesh, comment));
  if (ext == "glb") WriteTextFileAtomically(path, GlbBytes(mesh, o.name));
  return fmt::format("{}: {} vertices, {} faces", primitives, mesh.positions.size(),
                     mesh.face_count());
}

}  // namespace cuik::plot
