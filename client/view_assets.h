// The text assets of `cuik view`'s page, compiled into the binary from client/viewer/ (see
// client/viewer/viewer.cmake): "page" (the HTML template), "viewer" (its JavaScript), and
// three.js's "three_core", "three_module" and "three_orbit" (OrbitControls).
#pragma once

#include <string>

namespace cuik {

/// The asset called name (built once, kept for the process). Throws std::out_of_range for an
/// unknown name.
const std::string& ViewerAsset(const std::string& name);

}  // namespace cuik
