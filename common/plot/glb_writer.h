// Binary glTF 2.0 (`.glb`): one mesh with POSITION (with min/max), COLOR_0 (normalised RGBA bytes)
// and triangle indices (faces fanned), one double-sided material (blended when some colour is
// translucent), one node and one scene; a 12-byte header, a JSON chunk and a BIN chunk, each
// padded to 4 bytes, as the specification requires.
#pragma once

#include <string>

#include "plot/mesh.h"

namespace cuik::plot {

/// The `.glb` bytes of mesh; name becomes the node's and mesh's name.
std::string GlbBytes(const Mesh& mesh, const std::string& name);

}  // namespace cuik::plot
