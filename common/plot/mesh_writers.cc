#include "plot/mesh_writers.h"

#include <fmt/format.h>

#include <iterator>

namespace cuik::plot {
namespace {

void AppendFaces(const Mesh& mesh, int base, bool with_count, std::string& out) {
  auto it = std::back_inserter(out);
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    if (with_count) {
      fmt::format_to(it, "{}", mesh.face_size(f));
    } else {
      out += 'f';
    }
    for (uint32_t k = mesh.face_start[f]; k < mesh.face_start[f + 1]; ++k)
      fmt::format_to(it, " {}", mesh.indices[k] + base);
    out += '\n';
  }
}

}  // namespace

std::string PlyText(const Mesh& mesh, const std::string& comment) {
  std::string out = fmt::format(
      "ply\nformat ascii 1.0\ncomment {}\nelement vertex {}\n"
      "property float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
      "element face {}\nproperty list uchar uint vertex_indices\nend_header\n",
      comment, mesh.positions.size(), mesh.face_count());
  auto it = std::back_inserter(out);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto& c = mesh.colours[i];
    fmt::format_to(it, "{} {} {} {} {} {} {}\n", p.x(), p.y(), p.z(), c[0], c[1], c[2], c[3]);
  }
  AppendFaces(mesh, 0, true, out);
  return out;
}

std::string ObjText(const Mesh& mesh, const std::string& comment) {
  std::string out = fmt::format("# {}\n# {} vertices, {} faces\n", comment, mesh.positions.size(),
                                mesh.face_count());
  auto it = std::back_inserter(out);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto& c = mesh.colours[i];
    fmt::format_to(it, "v {} {} {} {:.3f} {:.3f} {:.3f}\n", p.x(), p.y(), p.z(), c[0] / 255.0,
                   c[1] / 255.0, c[2] / 255.0);
  }
  AppendFaces(mesh, 1, false, out);
  return out;
}

std::string OffText(const Mesh& mesh, const std::string& comment) {
  std::string out =
      fmt::format("COFF\n# {}\n{} {} 0\n", comment, mesh.positions.size(), mesh.face_count());
  auto it = std::back_inserter(out);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto& c = mesh.colours[i];
    fmt::format_to(it, "{} {} {} {:.3f} {:.3f} {:.3f} {:.3f}\n", p.x(), p.y(), p.z(), c[0] / 255.0,
                   c[1] / 255.0, c[2] / 255.0, c[3] / 255.0);
  }
  AppendFaces(mesh, 0, true, out);
  return out;
}

}  // namespace cuik::plot
