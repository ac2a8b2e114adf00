// `cuik view`'s C++ side: the scene embedded in the page holds every box, chart, node and path
// step with all coordinates, the world's shapes once, and per frame link poses computed by the
// kinematics that close the mechanism's loop.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "atlas/atlas_builder.h"
#include "atlas/atlas_format.h"
#include "atlas/manifold.h"
#include "client/view_data.h"
#include "client/view_page.h"
#include "client/world_problem.h"
#include "diag/diagnostic.h"
#include "expr/cuik_parser.h"
#include "io/file_text.h"
#include "kinematics/scalar_formulation.h"
#include "kinematics/world_system.h"
#include "param/params.h"
#include "plan/path_format.h"
#include "plan/tree_format.h"
#include "view/view_mechanism.h"

namespace cuik {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kFourbar = std::string(CUIK_SOURCE_DIR) + "/examples/fourbar/fourbar.world";
constexpr double kA = 1, kB = 3.2, kC = 2.4, kD = 3;  // the four-bar's bars (fourbar.world)

class ViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "cuik_view_XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string File(const std::string& name) const { return (dir_ / name).string(); }

  // The scene as read back from the page ViewerPage writes, so both ends are exercised.
  static json RoundTrip(const ViewRequest& request) {
    const std::string page = ViewerPage(ViewData(request), ViewTitle(request));
    return EmbeddedViewData(page);
  }

  fs::path dir_;
};

// A request naming the given files (GCC warns on designated initializers that leave fields out).
using FileField = std::string ViewRequest::*;
constexpr FileField kWorldFile = &ViewRequest::world, kBoxFile = &ViewRequest::boxes,
                    kPathFile = &ViewRequest::path, kAtlasFile = &ViewRequest::atlas,
                    kTreeFile = &ViewRequest::tree;
ViewRequest Request(std::initializer_list<std::pair<FileField, std::string>> files) {
  ViewRequest r;
  for (const auto& [field, file] : files) r.*field = file;
  return r;
}

// `.joints` of the four-bar for crank angle theta, one assembly mode (circle intersection).
std::vector<double> FourbarJoints(double theta) {
  const double bx = kA * std::cos(theta), by = kA * std::sin(theta);
  const double dx = kD - bx, dy = -by, e = std::hypot(dx, dy);
  const double along = (kB * kB - kC * kC + e * e) / (2 * e),
               h = std::sqrt(kB * kB - along * along);
  const double cx = bx + (along * dx - h * dy) / e, cy = by + (along * dy + h * dx) / e;
  const double phi = std::atan2(cy - by, cx - bx), psi = std::atan2(cy, cx - kD);
  return {theta, phi - theta, psi - phi, -psi};
}

// The path of a full crank turn in `.links` values, each step checked against the equations.
std::vector<std::vector<double>> FourbarPath(int steps) {
  Params params;
  params.representation = Representation::kFlinks;
  const auto p = LoadWorldProblem(kFourbar, params, Representation::kFlinks);
  const kinematics::ScalarFormulation& f = *p->generated.scalar;
  std::vector<std::vector<double>> path;
  for (int i = 0; i < steps; ++i) {
    const std::vector<double> q = FourbarJoints(2 * std::numbers::pi * i / steps);
    const auto x = kinematics::ScalarPoint(f, *p->mechanism, p->mechanism->PosesFromJoints(q),
                                           p->mechanism->LinkLengths(q), q);
    EXPECT_LT(MaxResidual(f.system, x), 1e-9) << "step " << i << " is off the manifold";
    std::vector<double> sample;
    for (size_t v = 0; v < x.size(); ++v)
      if (f.system.variables[v].kind == VariableKind::kSystem) sample.push_back(x[v]);
    path.push_back(sample);
  }
  return path;
}

// A box file of `count` small boxes about the steps of path (cycling), named by names.
std::string BoxFileText(const std::vector<std::vector<double>>& path,
                        const std::vector<std::string>& names, size_t count) {
  std::string sol = "% boxes about the steps of a crank turn\n";
  for (size_t b = 0; b < count; ++b) {
    const std::vector<double>& x = path[b % path.size()];
    sol += fmt::format("{} (err:0 tm:0):{{ {} ", b + 1, names.size());
    for (size_t i = 0; i < names.size(); ++i)
      sol += fmt::format("{}[{:.15g},{:.15g}] ", names[i], x[i] - 1e-7, x[i] + 1e-7);
    sol += "}\n";
  }
  return sol;
}

Eigen::Vector3d Apply(const json& pose, const Eigen::Vector3d& p) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i)
    out[i] = pose[4 * i].get<double>() * p.x() + pose[4 * i + 1].get<double>() * p.y() +
             pose[4 * i + 2].get<double>() * p.z() + pose[4 * i + 3].get<double>();
  return out;
}

int LinkIndex(const json& mech, const std::string& name) {
  for (size_t l = 0; l < mech["links"].size(); ++l)
    if (mech["links"][l]["name"] == name) return static_cast<int>(l);
  return -1;
}

// The loop of the four-bar closes in every frame: the coupler's and the rocker's far ends meet
// (the two branches from the ground), and the rocker turns about the ground's pivot D.
void ExpectLoopClosed(const json& mech, double tolerance) {
  const int ground = LinkIndex(mech, "ground"), coupler = LinkIndex(mech, "coupler"),
            rocker = LinkIndex(mech, "rocker"), crank = LinkIndex(mech, "crank");
  ASSERT_TRUE(ground >= 0 && coupler >= 0 && rocker >= 0 && crank >= 0);
  for (size_t f = 0; f < mech["frames"].size(); ++f) {
    const json& frame = mech["frames"][f];
    const Eigen::Vector3d c1 = Apply(frame[coupler], {kB, 0, 0});
    const Eigen::Vector3d c2 = Apply(frame[rocker], {kC, 0, 0});
    EXPECT_LT((c1 - c2).norm(), tolerance) << "frame " << f << ": coupler and rocker ends apart";
    const Eigen::Vector3d d1 = Apply(frame[rocker], {0, 0, 0});
    const Eigen::Vector3d d2 = Apply(frame[ground], {kD, 0, 0});
    EXPECT_LT((d1 - d2).norm(), tolerance) << "frame " << f << ": rocker off its pivot";
    const Eigen::Vector3d b1 = Apply(frame[crank], {kA, 0, 0});
    const Eigen::Vector3d b2 = Apply(frame[coupler], {0, 0, 0});
    EXPECT_LT((b1 - b2).norm(), tolerance) << "frame " << f << ": crank and coupler apart";
  }
}

TEST_F(ViewTest, PathFramesCloseTheLoopAndFollowTheCrank) {
  constexpr int kSteps = 24;
  const auto path = FourbarPath(kSteps);
  WriteTextFileAtomically(File("p_path.sol"), plan::PathFileText(path));
  const json data = RoundTrip(Request({{kWorldFile, kFourbar}, {kPathFile, File("p_path.sol")}}));

  ASSERT_TRUE(data.contains("path") && data.contains("mechanism"));
  EXPECT_EQ(data["path"]["points"].size(), static_cast<size_t>(kSteps));
  EXPECT_EQ(data["path"]["variables"].size(), path[0].size());
  const json& mech = data["mechanism"];
  EXPECT_EQ(mech["frame_source"], "path");
  EXPECT_EQ(mech["frame_items"].size(), static_cast<size_t>(kSteps));
  ASSERT_EQ(mech["frames"].size(), static_cast<size_t>(kSteps));
  ASSERT_EQ(mech["links"].size(), 4u);
  // fourbar.world: the ground has a box and two cylinders, the rocker a cylinder and a sphere.
  EXPECT_EQ(mech["links"][LinkIndex(mech, "ground")]["shapes"].size(), 3u);
  EXPECT_EQ(mech["links"][LinkIndex(mech, "crank")]["shapes"].size(), 1u);
  EXPECT_EQ(mech["links"][LinkIndex(mech, "rocker")]["shapes"].size(), 2u);
  EXPECT_EQ(mech["links"][LinkIndex(mech, "rocker")]["shapes"][1]["kind"], "sphere");
  for (const json& frame : mech["frames"]) EXPECT_EQ(frame.size(), 4u);
  ExpectLoopClosed(mech, 1e-9);
  // The crank tip is where step i puts it: the frames are the path's, in order.
  const int crank = LinkIndex(mech, "crank");
  for (int i = 0; i < kSteps; ++i) {
    const double theta = 2 * std::numbers::pi * i / kSteps;
    const Eigen::Vector3d tip = Apply(mech["frames"][i][crank], {kA, 0, 0});
    EXPECT_NEAR(tip.x(), kA * std::cos(theta), 1e-9) << i;
    EXPECT_NEAR(tip.y(), kA * std::sin(theta), 1e-9) << i;
  }
}

TEST_F(ViewTest, BoxesNamedByTheWorldGiveOneFramePerBox) {
  const auto path = FourbarPath(10);
  Params params;
  params.representation = Representation::kFlinks;
  const auto p = LoadWorldProblem(kFourbar, params, Representation::kFlinks);
  const std::vector<std::string> names = view::SystemVariableNames(*p->generated.scalar);
  const std::string sol = BoxFileText(path, names, path.size());
  WriteTextFileAtomically(File("b.sol"), sol);
  const json data = RoundTrip(Request({{kWorldFile, kFourbar}, {kBoxFile, File("b.sol")}}));
  ASSERT_EQ(data["boxes"]["lo"].size(), path.size());
  EXPECT_EQ(data["boxes"]["variables"].get<std::vector<std::string>>(), names);
  for (size_t b = 0; b < path.size(); ++b)
    for (size_t i = 0; i < names.size(); ++i) {
      EXPECT_NEAR(data["boxes"]["lo"][b][i].get<double>(), path[b][i] - 1e-7, 1e-12);
      EXPECT_NEAR(data["boxes"]["hi"][b][i].get<double>(), path[b][i] + 1e-7, 1e-12);
    }
  EXPECT_EQ(data["mechanism"]["frame_source"], "boxes");
  ASSERT_EQ(data["mechanism"]["frames"].size(), path.size());
  ExpectLoopClosed(data["mechanism"], 1e-6);  // box centres: on the manifold to the box size
}

// Huge box files get evenly spaced frames (the first and the last box included), each the FK of
// its box.
TEST_F(ViewTest, HugeBoxFilesAreSampledForFrames) {
  const auto path = FourbarPath(7);
  Params params;
  params.representation = Representation::kFlinks;
  const auto p = LoadWorldProblem(kFourbar, params, Representation::kFlinks);
  const std::vector<std::string> names = view::SystemVariableNames(*p->generated.scalar);
  constexpr size_t kBoxes = 6001;
  WriteTextFileAtomically(File("b.sol"), BoxFileText(path, names, kBoxes));
  const json data = RoundTrip(Request({{kWorldFile, kFourbar}, {kBoxFile, File("b.sol")}}));
  EXPECT_EQ(data["boxes"]["lo"].size(), kBoxes);
  const json& mech = data["mechanism"];
  const auto items = mech["frame_items"].get<std::vector<size_t>>();
  ASSERT_EQ(items.size(), 5000u);
  ASSERT_EQ(mech["frames"].size(), items.size());
  EXPECT_EQ(items.front(), 0u);
  EXPECT_EQ(items.back(), kBoxes - 1);
  for (size_t k = 1; k < items.size(); ++k) ASSERT_LT(items[k - 1], items[k]);
  // Frame k shows box items[k]: its crank is at that box's step of the turn.
  const int crank = LinkIndex(mech, "crank");
  for (size_t k = 0; k < items.size(); k += 611) {
    const double theta = 2 * std::numbers::pi * static_cast<double>(items[k] % path.size()) / 7;
    const Eigen::Vector3d tip = Apply(mech["frames"][k][crank], {kA, 0, 0});
    EXPECT_NEAR(tip.x(), kA * std::cos(theta), 1e-6) << k;
    EXPECT_NEAR(tip.y(), kA * std::sin(theta), 1e-6) << k;
  }
}

TEST_F(ViewTest, BoxesLackingASystemVariableAreRefused) {
  WriteTextFileAtomically(File("b.sol"), "1 (err:0 tm:0):{ 2 foo[0,1] bar[0,1] }\n");
  EXPECT_THROW(ViewData(Request({{kWorldFile, kFourbar}, {kBoxFile, File("b.sol")}})), InputError);
  // Without a world they are plain boxes.
  const json data = RoundTrip(Request({{kBoxFile, File("b.sol")}}));
  EXPECT_EQ(data["boxes"]["lo"].size(), 1u);
  EXPECT_FALSE(data.contains("mechanism"));
}

TEST_F(ViewTest, PathOfTheWrongSizeForTheWorldIsRefused) {
  WriteTextFileAtomically(File("p_path.sol"), plan::PathFileText({{0, 1, 2}, {1, 2, 3}}));
  EXPECT_THROW(ViewData(Request({{kWorldFile, kFourbar}, {kPathFile, File("p_path.sol")}})),
               InputError);
  const json data = RoundTrip(Request({{kPathFile, File("p_path.sol")}}));
  EXPECT_EQ(data["path"]["variables"], json({"x1", "x2", "x3"}));
  EXPECT_EQ(data["path"]["points"][1], json({1.0, 2.0, 3.0}));
}

TEST_F(ViewTest, TreeNodesAndParentsAreEmbedded) {
  plan::SearchTree tree;
  for (int i = 0; i < 7; ++i) {
    plan::TreeNode n;
    n.x = Eigen::Vector2d(i, i * i);
    n.parent = i == 0 || i == 4 ? -1 : (i < 4 ? i - 1 : 4);
    n.tree = i >= 4;
    tree.nodes.push_back(n);
  }
  WriteTextFileAtomically(File("t.rrt"), plan::TreeFileText(tree, {"p", "q"}));
  const json data = RoundTrip(Request({{kTreeFile, File("t.rrt")}}));
  const json& t = data["tree"];
  EXPECT_EQ(t["variables"], json({"p", "q"}));
  ASSERT_EQ(t["nodes"].size(), 7u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(t["parents"][i], tree.nodes[i].parent);
    EXPECT_EQ(t["trees"][i], tree.nodes[i].tree);
    EXPECT_EQ(t["nodes"][i], json({double(i), double(i * i)}));
  }
}

// A sphere's atlas: each chart a polygon in its tangent plane, vertices in boundary order.
TEST_F(ViewTest, AtlasChartsBecomeTangentPolygons) {
  Params params;
  const System sphere = ParseCuik(
      "[SYSTEM VARS]\n x : [-2, 2]\n y : [-2, 2]\n z : [-2, 2]\n[SYSTEM EQS]\n x^2 + y^2 + z^2 = "
      "1;\n",
      "sphere.cuik", params);
  params.r = 0.4;
  params.n_dof = 2;
  params.epsilon = 1e-9;
  const atlas::ManifoldEquations eq(sphere);
  const atlas::AtlasBuild build =
      atlas::BuildAtlas(eq, Eigen::Vector3d(0, 0, 1), atlas::AtlasOptionsFromParams(params));
  WriteTextFileAtomically(File("s.atlas"), atlas::AtlasText(build.atlas, {"x", "y", "z"}));
  const json data = RoundTrip(Request({{kAtlasFile, File("s.atlas")}}));
  const json& a = data["atlas"];
  EXPECT_EQ(a["k"], 2);
  EXPECT_EQ(a["charts"], build.atlas.size());
  ASSERT_EQ(a["polygons"].size(), static_cast<size_t>(build.atlas.size()));
  for (size_t c = 0; c < a["polygons"].size(); ++c) {
    const Eigen::Vector3d centre = build.atlas.chart(static_cast<int>(c)).frame.centre;
    const json& poly = a["polygons"][c];
    ASSERT_GE(poly.size(), 3u);
    int turn = 0;
    for (size_t i = 0; i < poly.size(); ++i) {
      const auto v = poly[i].get<std::vector<double>>();
      const auto w = poly[(i + 1) % poly.size()].get<std::vector<double>>();
      const Eigen::Vector3d p(v[0], v[1], v[2]), q(w[0], w[1], w[2]);
      EXPECT_NEAR((p - centre).dot(centre), 0, 1e-9) << "chart " << c << ": off its tangent plane";
      EXPECT_LE((p - centre).norm(), 1.01 * 0.4 * std::sqrt(2.0) + 1e-9);
      turn += (p - centre).cross(q - centre).dot(centre) > 0 ? 1 : -1;
    }
    EXPECT_EQ(std::abs(turn), static_cast<int>(poly.size()))
        << "chart " << c << ": vertices out of boundary order";
  }
}

TEST_F(ViewTest, PageIsSelfContained) {
  json data;
  data["title"] = "t</script>";
  const std::string page = ViewerPage(data, "x<y");
  for (const char* marker : {"@THREE_CORE@", "@THREE_MODULE@", "@CUIK_DATA@", "@CUIK_VIEWER@"})
    EXPECT_EQ(page.find(marker), std::string::npos) << marker;
  EXPECT_NE(page.find("class WebGLRenderer"), std::string::npos);  // three.js is inline
  EXPECT_NE(page.find("class OrbitControls"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);  // nothing fetched
  EXPECT_EQ(page.find("t</script>"), std::string::npos);  // the data cannot end its script
  EXPECT_EQ(EmbeddedViewData(page)["title"], "t</script>");
  EXPECT_NE(page.find("<title>x&lt;y</title>"), std::string::npos);
}

// A mesh body is embedded with its vertices and faces, hidden shapes are not, obstacles are.
TEST_F(ViewTest, MeshesObstaclesAndHiddenShapes) {
  WriteTextFileAtomically(File("tet.off"),
                          "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                          "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  WriteTextFileAtomically(File("m.world"),
                          "[LINKS]\n"
                          " base : color (0.2,0.4,0.6) body \"tet.off\"\n"
                          " arm : box (0,0,0) (1,0.1,0.1) sphere 0.2 (1,0,0) hidden\n"
                          "[JOINTS]\n"
                          " revolute: base (0,0,0) (0,0,1) arm (0,0,0) (0,0,1)\n"
                          "[OBSTACLES]\n"
                          " wall : box (2,-1,0) (2.1,1,1)\n");
  const json data = RoundTrip(Request({{kWorldFile, File("m.world")}}));
  const json& mech = data["mechanism"];
  const json& base = mech["links"][LinkIndex(mech, "base")]["shapes"];
  ASSERT_EQ(base.size(), 1u);
  EXPECT_EQ(base[0]["kind"], "mesh");
  EXPECT_EQ(base[0]["vertices"].size(), 4u);
  EXPECT_EQ(base[0]["faces"].size(), 4u);
  EXPECT_EQ(base[0]["faces"][0], json({0, 2, 1}));
  EXPECT_NEAR(base[0]["color"][2].get<double>(), 0.6, 1e-12);
  const json& arm = mech["links"][LinkIndex(mech, "arm")]["shapes"];
  ASSERT_EQ(arm.size(), 1u);  // the hidden sphere is left out
  EXPECT_EQ(arm[0]["kind"], "box");
  ASSERT_EQ(mech["obstacles"].size(), 1u);
  EXPECT_EQ(mech["obstacles"][0]["points"][1], json({2.1, 1.0, 1.0}));
}

TEST_F(ViewTest, WorldAloneGivesOneFrameOfShapes) {
  const json data = RoundTrip(Request({{kWorldFile, kFourbar}}));
  EXPECT_EQ(data["mechanism"]["frames"].size(), 1u);
  EXPECT_EQ(data["mechanism"]["frame_source"], "rest");
  EXPECT_FALSE(data.contains("boxes"));
}

}  // namespace
}  // namespace cuik
