#include "plot/glb_writer.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

namespace cuik::plot {
namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
constexpr int kFloat = 5126, kUnsignedByte = 5121, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

template <typename T>
void Append(std::string& out, const T& value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));  // glTF is little-endian, as are the machines we run on
  out.append(bytes, sizeof(T));
}

void Pad(std::string& s, char fill) {
  while (s.size() % 4 != 0) s += fill;
}

// Positions, colours and indices, and the accessors that describe them.
nlohmann::json MeshBuffers(const Mesh& mesh, std::string& bin) {
  const size_t nv = mesh.positions.size();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
  Eigen::Vector3f hi = -lo;
  for (const Eigen::Vector3f& p : mesh.positions) {
    Append(bin, p.x()), Append(bin, p.y()), Append(bin, p.z());
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const size_t colour_offset = bin.size();
  for (const auto& c : mesh.colours) bin.append(reinterpret_cast<const char*>(c.data()), 4);
  const size_t index_offset = bin.size();
  size_t n_indices = 0;
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    const uint32_t s = mesh.face_start[f];
    for (uint32_t k = 1; k + 1 < mesh.face_size(f); ++k) {
      Append(bin, mesh.indices[s]), Append(bin, mesh.indices[s + k]),
          Append(bin, mesh.indices[s + k + 1]);
      n_indices += 3;
    }
  }
  nlohmann::json j;
  j["bufferViews"] = {
      {{"buffer", 0}, {"byteOffset", 0}, {"byteLength", colour_offset}, {"target", kArrayBuffer}},
      {{"buffer", 0},
       {"byteOffset", colour_offset},
       {"byteLength", index_offset - colour_offset},
       {"target", kArrayBuffer}},
      {{"buffer", 0},
       {"byteOffset", index_offset},
       {"byteLength", bin.size() - index_offset},
       {"target", kElementArrayBuffer}}};
  j["accessors"] = {{{"bufferView", 0},
                     {"componentType", kFloat},
                     {"count", nv},
                     {"type", "VEC3"},
                     {"min", {lo.x(), lo.y(), lo.z()}},
                     {"max", {hi.x(), hi.y(), hi.z()}}},
                    {{"bufferView", 1},
                     {"componentType", kUnsignedByte},
                     {"normalized", true},
                     {"count", nv},
                     {"type", "VEC4"}},
                    {{"bufferView", 2},
                     {"componentType", kUnsignedInt},
                     {"count", n_indices},
                     {"type", "SCALAR"},
                     {"min", nlohmann::json::array({0})},
                     {"max", nlohmann::json::array({nv - 1})}}};
  return j;
}

}  // namespace

std::string GlbBytes(const Mesh& mesh, const std::string& name) {
  nlohmann::json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "cuik"}};
  gltf["scene"] = 0;
  std::string bin;
  if (mesh.positions.empty() || mesh.triangle_count() == 0) {
    gltf["scenes"] = nlohmann::json::array({nlohmann::json{{"nodes", nlohmann::json::array()}}});
  } else {
    const nlohmann::json buffers = MeshBuffers(mesh, bin);
    gltf["bufferViews"] = buffers["bufferViews"];
    gltf["accessors"] = buffers["accessors"];
    gltf["buffers"] = nlohmann::json::array({nlohmann::json{{"byteLength", bin.size()}}});
    const bool translucent = std::any_of(mesh.colours.begin(), mesh.colours.end(),
                                         [](const auto& c) { return c[3] < 255; });
    nlohmann::json material = {
        {"name", "vertex colours"},
        {"pbrMetallicRoughness",
         {{"baseColorFactor", {1, 1, 1, 1}}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}},
        {"doubleSided", true}};
    if (translucent) material["alphaMode"] = "BLEND";
    gltf["materials"] = nlohmann::json::array({material});
    nlohmann::json primitive = {{"attributes", {{"POSITION", 0}, {"COLOR_0", 1}}},
                                {"indices", 2},
                                {"material", 0},
                                {"mode", 4}};
    nlohmann::json mesh_json = {{"name", name}, {"primitives", nlohmann::json::array({primitive})}};
    gltf["meshes"] = nlohmann::json::array({mesh_json});
    gltf["nodes"] = nlohmann::json::array({nlohmann::json{{"name", name}, {"mesh", 0}}});
    gltf["scenes"] = nlohmann::json::array({nlohmann::json{{"nodes", nlohmann::json::array({0})}}});
  }
  std::string json = gltf.dump();
  Pad(json, ' ');
  Pad(bin, '\0');
  std::string out;
  const uint32_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());
  Append(out, kMagic), Append(out, uint32_t{2}), Append(out, total);
  Append(out, static_cast<uint32_t>(json.size())), Append(out, kJsonChunk);
  out += json;
  if (!bin.empty()) {
    Append(out, static_cast<uint32_t>(bin.size())), Append(out, kBinChunk);
    out += bin;
  }
  return out;
}

}  // namespace cuik::plot
