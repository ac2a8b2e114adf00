// Internal to world_reader: the recursive-descent parser of one `.world` file. Included files get
// their own FileParser sharing one WorldBuild. The methods are spread over world_parser.cc
// (sections, names, expressions, constants, includes), world_geometry.cc (points, colours,
// transforms, shapes), world_links.cc (links, obstacles), world_joints.cc, world_legs.cc and
// world_collisions.cc.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "expr/constant_expression.h"
#include "expr/lexer.h"
#include "param/params.h"
#include "world/collision_table.h"
#include "world/mesh_reader.h"
#include "world/world.h"

namespace cuik::world {

/// What all the files of one world share while it is read.
struct WorldBuild {
  WorldBuild(const Params& p, std::string top) : params(p), top_file(std::move(top)) {}
  const Params& params;                               ///< for PARAMETER(NAME)
  std::string top_file;                               ///< the top-level world file
  World world;                                        ///< what is being built
  std::unordered_map<std::string, double> constants;  ///< by (prefixed) name
  std::map<std::string, MeshFile> meshes;             ///< loaded once per resolved path
  CollisionTable collisions;                          ///< `[COLLISIONS]` state
  std::vector<std::string> include_stack;             ///< canonical paths of open files
  std::set<std::string> include_prefixes;             ///< full prefixes already used
  int includes = 0;                                   ///< files included so far
  int shapes = 0;                                     ///< shapes declared so far
  bool previous_revolute = false;                     ///< last joint statement was (c)revolute
};

/// Parses one file into a WorldBuild.
class FileParser {
 public:
  /// text is the file's content; prefix ("" or "a__b__") is prepended to every identifier.
  FileParser(WorldBuild& build, std::string text, std::string file, std::string prefix, int depth);
  /// Parses the whole file (and the files it includes).
  void Parse();

 private:
  // --- world_parser.cc
  bool AtSectionStart();
  bool AtEnd() { return tokens_.Peek().kind == TokenKind::kEnd; }
  bool AtStatementEnd() { return AtEnd() || AtSectionStart(); }
  void ParseConstants();
  void ParseIncludes();
  void ParseInclude();
  void ParseEquations();
  std::string ReadReference(const Token& first);
  std::string ReadDeclaredName(const Token& name, const char* what);
  int FindLinkOrFail(const Token& at, const std::string& name, const char* role);
  double Expr();
  double Resolve(TokenStream& ts, const Token& name);
  bool StartsExpression(const Token& t);
  Interval Range(const char* what);
  bool AcceptWord(const char* word);
  Token ExpectWord(const char* word, const std::string& context);
  Token ExpectString(const std::string& context);
  [[noreturn]] void Fail(const Token& at, const std::string& message) const;
  SourceLocation Where(const Token& t) const { return tokens_.Where(t); }
  std::string Resolved(const std::string& name) const;

  // --- world_geometry.cc
  Eigen::Vector3d Point(const Eigen::Vector3d* previous, int link);
  Eigen::Vector3d OffsetPoint(const Eigen::Vector3d& anchor);
  Eigen::Vector3d VertexReference(int link);
  bool StartsColor();
  Color ParseColor();
  Color ParseColorSum(int depth);
  Eigen::Isometry3d Transforms();
  Eigen::Isometry3d TransformFactor();
  bool StartsShape();
  Shape ParseShape(const Color& color);
  void ParseShapeGeometry(const Token& kind, Shape& shape);
  void ParseShapeOptions(Shape& shape);
  void LoadMesh(const Token& body, Shape& shape);
  int GranularityValue();

  // --- world_links.cc
  void ParseLinks();
  void ParseLink();
  void ParseLinkDynamics(Link& link);
  std::function<Eigen::Matrix3d(double)> ParseInertia();
  int AddLink(Link link, const Token& at);
  void ParseObstacles();

  // --- world_joints.cc
  void ParseJoints();
  void ParseJoint();
  void ParseFix(const Token& keyword);
  void ParseAxisJoint(const Token& keyword, JointKind kind);
  void ParseRevoluteLimits(Joint& joint);
  void ParseSpherical(const Token& keyword);
  void ParseUniversal(const Token& keyword);
  void ParseInPatch(const Token& keyword);
  void ParseAvoidLimits(Joint& joint);
  void ParseDynamics(Joint& joint);
  bool ParseDynamicsOption(JointDynamics& dynamics);
  Eigen::Vector3d Axis(const Token& at, const Eigen::Vector3d& from, const Eigen::Vector3d& to);
  void CheckReference(const Token& at, const Eigen::Vector3d& reference,
                      const Eigen::Vector3d* axis);
  std::vector<Token> LinkPair(const Token& keyword, Joint& joint, int points_a, int points_b);
  int AddJoint(Joint joint, const Token& at);

  // --- world_legs.cc
  void ParseLeg(const Token& keyword);

  // --- world_collisions.cc
  void ParseCollisions();
  void ParseCollisionDirective();

  WorldBuild& build_;
  std::string text_;  // owns the text tokens_ views
  std::string file_;
  std::string prefix_;
  int depth_;
  int first_link_;
  int first_obstacle_;
  TokenStream tokens_;
  ExpressionDialect dialect_;
};

}  // namespace cuik::world
