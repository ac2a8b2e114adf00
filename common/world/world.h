// A mechanism and its environment as described by a `.world` file (FORMATS.md §2): links with
// their shapes, joints, obstacles and the collision pairs to check. Read by world/world_reader.h;
// turned into equations by kinematics/; checked for collisions by collide/; drawn by the viewers.
//
// Geometry is expressed in the frame of the link (or the world, for obstacles) it belongs to.
// Everything here is plain data: a World is copyable and holds no handles to files or libraries.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "diag/diagnostic.h"
#include "interval/interval.h"

namespace cuik::world {

/// An RGB colour with components in [0, 1].
struct Color {
  double r = 0.5, g = 0.5, b = 0.0;  ///< default link colour (0.5, 0.5, 0)
};

/// A polygon mesh: vertices and faces given as vertex indices (convex or not, 3 or more each).
struct Mesh {
  std::vector<Eigen::Vector3d> vertices;  ///< in the frame of the owning link or obstacle
  std::vector<std::vector<int>> faces;    ///< each face lists vertex indices, counter-clockwise
};

/// The geometric primitive of a shape.
enum class ShapeKind {
  kMesh,      ///< `body "file"`: a mesh read from an OFF/COFF/STL file (a file that names a
              ///< CYLINDER/SPHERE/LINE/SEGMENTS gives that kind instead, mesh_file still set)
  kBox,       ///< `box (p1) (p2)`: axis-aligned box between opposite corners points[0], points[1]
  kPrism,     ///< `prism (p1) (p2) (p3) h`: triangle points[0..2] extruded by height along +normal
  kSphere,    ///< `sphere r (c)`: centre points[0], radius
  kCylinder,  ///< `cylinder r (p1) (p2)`: axis points[0] to points[1], radius
  kLine,      ///< `line (p1) (p2)`: a segment, drawn only (it collides as nothing)
  kSegments,  ///< `segments (...)`: a polyline through points, drawn only
};

/// Whether a shape is drawn and whether it collides.
enum class ShapeStatus {
  kNormal,      ///< drawn and collides
  kHidden,      ///< collides, not drawn
  kDecoration,  ///< drawn, never collides
};

/// One shape of a link or obstacle.
struct Shape {
  ShapeKind kind = ShapeKind::kBox;             ///< primitive
  ShapeStatus status = ShapeStatus::kNormal;    ///< drawn / collides
  Color color;                                  ///< display colour
  int granularity = 0;                          ///< tessellation hint for drawing (0 = default)
  std::vector<Eigen::Vector3d> points;          ///< defining points (see ShapeKind)
  double radius = 0.0;                          ///< sphere and cylinder radius
  double height = 0.0;                          ///< prism height
  std::shared_ptr<const Mesh> mesh;             ///< kMesh: the loaded mesh (shared, immutable)
  std::string mesh_file;                        ///< `body`: the file read, as resolved
  SourceLocation where;                         ///< where the shape is declared

  /// True when the shape takes part in collision checks.
  bool Collides() const {
    return status != ShapeStatus::kDecoration && kind != ShapeKind::kLine &&
           kind != ShapeKind::kSegments;
  }
};

/// How a link's pose is represented in the equations (FORMATS.md §2.5).
enum class LinkKind {
  kRigid,     ///< full rotation (u, v, w frame)
  kAxisX,     ///< a bar from its origin along +X (sph_sph legs): only the unit director u matters
  kDeformX,   ///< a bar of variable length along +X (sph_prs_sph, spring legs): director and length
  kConnection,  ///< c_cable / c_spring / c_leg: drawn and collision-checked, imposes nothing
};

/// Which connector a kConnection link is (`c_cable`, `c_spring`, `c_leg`).
enum class ConnectionKind { kNone, kCable, kSpring, kLeg };

/// A rigid body of the mechanism. links[0] of a World is the ground.
///
/// Bar links (kAxisX, kDeformX, kConnection) are created by the leg joints of FORMATS.md §2.3 and
/// lie along +X of their own frame. On kAxisX links coordinates are plain lengths (the far end is
/// at (length, 0, 0)). On kDeformX and kConnection links X coordinates are fractions of the current
/// length l: the point (x, y, z) of the bar frame is at (x * l, y, z), so (1, 0, 0) is always the
/// far end; the shapes of such links keep their radii (only their defining points are mapped).
struct Link {
  std::string name;                      ///< identifier (with `prefix__` when included)
  LinkKind kind = LinkKind::kRigid;      ///< how its pose is parametrised
  std::vector<Shape> shapes;             ///< geometry in the link frame
  Color color;                           ///< default colour of its shapes
  bool end_effector = false;             ///< declared with `-` instead of `:`
  double length = 0.0;                   ///< kAxisX: bar length
  Interval length_range;                 ///< kDeformX: allowed length (l_<name> variable)
  double rest_length = 0.0;              ///< springs: rest length (0 = none)
  double stiffness = 0.0;                ///< springs: stiffness (0 = none)
  double mass = 0.0;                     ///< `mass m` (accepted, unused by kinematics)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< `inertia matrix` (accepted)
  Eigen::Isometry3d inertial_frame = Eigen::Isometry3d::Identity();  ///< `inertial frame`
  ConnectionKind connection = ConnectionKind::kNone;  ///< kConnection: which connector
  std::array<int, 2> connected = {-1, -1};  ///< kConnection: the links whose points it joins
  std::array<Eigen::Vector3d, 2> connection_points = {Eigen::Vector3d::Zero(),
                                                      Eigen::Vector3d::Zero()};
                                         ///< kConnection: its end points, each in the frame of
                                         ///< connected[i] (the bar runs from [0] to [1])
  SourceLocation where;                  ///< declaration
};

/// The joint types of FORMATS.md §2.3 after expansion (sph_sph and friends become a bar link and
/// two spherical joints; free joints are added for links no joint reaches).
enum class JointKind {
  kFix,        ///< 0 DOF: B's frame = A's frame * transform
  kRevolute,   ///< 1 DOF about the axis points[0]->points[1] on A, points[2]->points[3] on B
  kCRevolute,  ///< revolute whose angle equals that of joint `coupled_to`
  kPrismatic,  ///< 1 DOF along points[0]->points[1] on A (points[2]->points[3] on B)
  kSpherical,  ///< 3 DOF about the common point points[0] (on A) = points[1] (on B)
  kUniversal,  ///< 2 DOF: first axis points[0]->points[1] on A, second points[2]->points[3] on B
  kInPatch,    ///< 3 DOF: point points[0] with normal end points[1] on A, patch points[2..5] on B
  kFree,       ///< 6 DOF: added automatically between the ground and an unreachable link
};

/// Dynamic options of a joint (accepted and kept; the kinematic tools do not use them).
struct JointDynamics {
  std::optional<double> velocity;      ///< `velocity v`
  std::optional<double> acceleration;  ///< `acceleration a`
  std::optional<double> effort;        ///< `effort|torque|force e`
  std::optional<double> cost;          ///< `cost c`
  double friction = 0.0;               ///< `friction f`
  double damping = 0.0;                ///< `damping d`
};

/// A joint between links link_a and link_b (indices into World::links).
///
/// Points are in the frame of the link they follow in the file, with `+(d)` offsets already
/// resolved against the previous point and vertex references (`N`, `B:N`) resolved against the
/// link's shapes. Layout of `points` per kind:
///  * kFix: empty (see transform);
///  * kRevolute, kCRevolute, kPrismatic `A (P1) (Q1) B (P2) (Q2)`: {P1, Q1, P2, Q2};
///  * kSpherical `A (P) B (P')`: {P, P'};
///  * kUniversal `A (Q1) (P1) B (Q2) (R2)`: {Q1, P1, Q2, R2} (axes Q1->P1 on A, Q2->R2 on B);
///  * kInPatch `A (P) (N) B (p0) (p1) (p2) (p3)`: {P, N, p0, p1, p2, p3};
///  * kFree: empty.
/// The end joints a leg creates (FORMATS.md §2.3) follow the same layouts: `sph_sph L : A (P)
/// B (P')` gives spherical {P, (0,0,0)} between A and L and spherical {(end,0,0), P'} between L
/// and B, where end is L's length for kAxisX links and 1 (the far end) for kDeformX ones;
/// `xyspring` gives revolute joints about +Z: {P, P+(0,0,1), (0,0,0), (0,0,1)} and
/// {(1,0,0), (1,0,1), P', P'+(0,0,1)}.
///
/// `reference` holds the reference vectors as read (not normalised, never zero), each relative to
/// the joint's anchor on its own link: revolute/crevolute `R1 - P1` (on A) and `R2 - P2` (on B),
/// both perpendicular to their link's axis; spherical `R1 - P` and `R2 - P'`; universal `S1 - Q1`
/// (on A, perpendicular to Q1->P1) and `T2 - Q2` (on B, perpendicular to Q2->R2).
struct Joint {
  JointKind kind = JointKind::kFix;       ///< type
  int link_a = 0;                         ///< first link
  int link_b = 0;                         ///< second link
  std::vector<Eigen::Vector3d> points;    ///< anchor points, layout per JointKind
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  ///< kFix: A-frame -> B-frame
  bool has_range = false;                 ///< `range` given (prismatic: always)
  Interval range;                         ///< revolute/prismatic/universal first axis; spherical
                                          ///< cone: [0, alpha]
  Interval range2;                        ///< universal second axis
  bool has_reference = false;             ///< reference vectors given
  std::array<Eigen::Vector3d, 2> reference = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
                                          ///< reference points R1 (on A) and R2 (on B); as
                                          ///< vectors from the joint's anchor on each link
  int coupled_to = -1;                    ///< kCRevolute: index of the master joint
  bool avoid_limits = false;              ///< `avoid limits [w]` (off when a range is a point)
  double avoid_weight = 1.0;              ///< weight of that term
  JointDynamics dynamics;                 ///< dynamic options
  SourceLocation where;                   ///< declaration

  /// Number of degrees of freedom (crevolute: 0, it reuses its master's).
  int Dof() const;
};

/// A fixed body of the environment.
struct Obstacle {
  std::string name;  ///< identifier
  Shape shape;       ///< geometry in the world frame
  SourceLocation where;  ///< declaration
};

/// A pair of elements whose collision is checked: two links, or a link and an obstacle.
struct CollisionPair {
  int link = 0;              ///< index into World::links
  int other = 0;             ///< index into links or obstacles, per with_obstacle
  bool with_obstacle = false;  ///< `other` indexes World::obstacles
  friend bool operator==(const CollisionPair&, const CollisionPair&) = default;
};

/// A whole `.world` file with its includes resolved.
struct World {
  std::vector<Link> links;            ///< links[0] is the ground
  std::vector<Joint> joints;          ///< in declaration order, then automatic free joints
  std::vector<Obstacle> obstacles;    ///< in declaration order
  std::vector<CollisionPair> collisions;  ///< pairs to check, without duplicates, sorted by
                                          ///< (with_obstacle, link, other); link < other for
                                          ///< link-link pairs
  std::vector<std::pair<std::string, double>> constants;  ///< `[CONSTANTS]`, in order
  std::string equations_file;         ///< `[EQUATIONS]` file, resolved path ("" when none)
  SourceLocation equations_where;     ///< where `[EQUATIONS]` names that file
  std::string source_file;            ///< path of the `.world` read
  std::string source_text;            ///< its text

  /// Index of the link called name (exact match), or -1.
  int FindLink(const std::string& name) const;
  /// Index of the obstacle called name, or -1.
  int FindObstacle(const std::string& name) const;
};

}  // namespace cuik::world
