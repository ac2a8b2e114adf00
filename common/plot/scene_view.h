// A 3-D view of a Scene as a 2-D picture: every axis scaled to [-1, 1], rotated by an azimuth
// and an elevation, projected orthographically; the mesh's faces are drawn far to near (painter's
// algorithm) and shaded by the angle of their normal to the viewer, with an axis triad.
#pragma once

#include <string>

#include "plot/figure.h"
#include "plot/mesh.h"
#include "plot/scene.h"

namespace cuik::plot {

/// Viewing direction, in degrees.
struct ViewAngles {
  double azimuth = 35;    ///< about the Z axis, from X
  double elevation = 25;  ///< above the XY plane
};

/// The picture of scene seen from angles (meshes made with mesh options).
Figure SceneView(const Scene& scene, const ViewAngles& angles, const MeshOptions& mesh,
                 const std::string& title);

}  // namespace cuik::plot
