// The geometry and writers of common/plot: ticks, components (against a brute-force reference),
// chart polygons, meshes, glTF and Geomview structure.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <numeric>
#include <random>

#include "atlas/chart_polytope.h"
#include "diag/diagnostic.h"
#include "plot/atlas_scene.h"
#include "plot/components.h"
#include "plot/gcl_writer.h"
#include "plot/glb_writer.h"
#include "plot/mesh.h"
#include "plot/ticks.h"

namespace cuik::plot {
namespace {

TEST(NiceTicks, StepsAreOneTwoOrFiveTimesAPowerOfTenAndCoverTheRange) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1000, 1000), e(-6, 6);
  for (int trial = 0; trial < 2000; ++trial) {
    const double lo = u(rng) * std::pow(10, e(rng));
    const double hi = lo + std::pow(10, e(rng));
    const double step = NiceStep(lo, hi);
    const double mantissa = step / std::pow(10, std::floor(std::log10(step) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << step;
    const std::vector<double> t = NiceTicks(lo, hi);
    ASSERT_GE(t.size(), 3u) << lo << " " << hi;
    EXPECT_LE(t.size(), 12u);
    EXPECT_GE(t.front(), lo - step * 1e-6);
    EXPECT_LE(t.back(), hi + step * 1e-6);
    EXPECT_LT(t.front() - lo, step * (1 + 1e-9));
    EXPECT_LT(hi - t.back(), step * (1 + 1e-9));
    for (size_t i = 1; i < t.size(); ++i)
      EXPECT_NEAR(t[i] - t[i - 1], step, step * 1e-6 + std::abs(t[i]) * 1e-13);
  }
  EXPECT_EQ(NiceTicks(0, 1), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  EXPECT_EQ(TickLabel(0.6000000000000001, 0.2), "0.6");
  EXPECT_EQ(TickLabel(-1e-17, 0.5), "0.0");
  EXPECT_EQ(TickLabel(20, 5), "20");
}

Box B(std::initializer_list<std::pair<double, double>> sides) {
  Box b;
  for (auto [lo, hi] : sides) b.push_back(Interval(lo, hi));
  return b;
}

TEST(Components, ChainsAndGaps) {
  const std::vector<Box> boxes = {B({{0, 1}, {0, 1}}), B({{1, 2}, {0.5, 1.5}}), B({{5, 6}, {0, 1}}),
                                  B({{2.0005, 3}, {1, 2}}), B({{6.1, 7}, {0, 1}})};
  ComponentOptions o;
  o.tolerance = 1e-3;
  Components c = ConnectedComponents(boxes, o);
  EXPECT_EQ(c.count, 3);
  EXPECT_EQ(c.label, (std::vector<int>{0, 0, 1, 0, 2}));
  o.tolerance = 0.2;  // now 5..6 and 6.1..7 touch
  c = ConnectedComponents(boxes, o);
  EXPECT_EQ(c.count, 2);
  o.tolerance = 0;  // the 0.0005 gap splits the chain
  EXPECT_EQ(ConnectedComponents(boxes, o).count, 4);
}

TEST(Components, WrapAroundOfACircularVariable) {
  // Two arcs meeting only through ±pi on variable 0, and a box elsewhere on variable 1.
  std::vector<Box> boxes;
  for (double a = -M_PI; a < -2.0; a += 0.1) boxes.push_back(B({{a, a + 0.1}, {0, 1}}));
  for (double a = 2.0; a < M_PI - 1e-9; a += 0.1)
    boxes.push_back(B({{a, std::min(a + 0.1, M_PI)}, {0, 1}}));
  boxes.push_back(B({{0, 0.1}, {5, 6}}));
  ComponentOptions o;
  EXPECT_EQ(ConnectedComponents(boxes, o).count, 3);
  o.circular = {true, false};
  const Components c = ConnectedComponents(boxes, o);
  EXPECT_EQ(c.count, 2);
  EXPECT_EQ(c.label.front(), c.label[boxes.size() - 2]);
  EXPECT_TRUE(BoxesTouch(boxes.front(), boxes[boxes.size() - 2], o));
}

// Components by comparing every pair, the definition the fast version must match.
std::vector<int> BruteForce(const std::vector<Box>& boxes, const ComponentOptions& o) {
  std::vector<int> label(boxes.size(), -1);
  int next = 0;
  for (size_t s = 0; s < boxes.size(); ++s) {
    if (label[s] >= 0) continue;
    std::vector<size_t> stack{s};
    label[s] = next;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      for (size_t j = 0; j < boxes.size(); ++j)
        if (label[j] < 0 && BoxesTouch(boxes[i], boxes[j], o)) label[j] = next, stack.push_back(j);
    }
    ++next;
  }
  return label;
}

TEST(Components, MembersFollowAChainFromItsFirstBox) {
  // A chain of 200 boxes, each touching only its neighbours, shuffled with an end box first.
  std::vector<int> position(200);
  std::iota(position.begin(), position.end(), 0);
  std::shuffle(position.begin() + 1, position.end(), std::mt19937(5));
  std::vector<Box> boxes;
  for (int p : position) boxes.push_back(B({{p * 1.0, p + 1.0}, {0, 1}}));
  const Components c = ConnectedComponents(boxes, {});
  ASSERT_EQ(c.count, 1);
  ASSERT_EQ(c.members[0].size(), 200u);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(position[c.members[0][i]], i);
}

TEST(Components, MatchesAllPairsOnRandomBoxes) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 6; ++trial) {
    std::uniform_real_distribution<double> pos(-M_PI, M_PI), width(0.01, trial % 2 ? 0.6 : 0.15);
    std::vector<Box> boxes;
    for (int k = 0; k < 700; ++k) {
      Box b;
      for (int i = 0; i < 3; ++i) {
        const double lo = pos(rng);
        b.push_back(Interval(lo, std::min(M_PI, lo + width(rng))));
      }
      boxes.push_back(b);
    }
    ComponentOptions o;
    o.tolerance = 0.01;
    if (trial >= 2) o.circular = {true, false, trial >= 4};
    const Components c = ConnectedComponents(boxes, o);
    EXPECT_EQ(c.label, BruteForce(boxes, o)) << "trial " << trial;
    EXPECT_GT(c.count, 1);
    EXPECT_LT(c.count, 700);
  }
}

TEST(Components, HundredThousandBoxesInTenChainsQuickly) {
  std::vector<Box> boxes;
  for (int k = 0; k < 10000; ++k)
    for (int chain = 0; chain < 10; ++chain) {
      const double x = k * 0.01, y = chain * 1.0 + 0.3 * std::sin(x);
      boxes.push_back(B({{x, x + 0.0101}, {y - 0.02, y + 0.02}, {0, 0.01}, {-1, 1}}));
    }
  std::shuffle(boxes.begin(), boxes.end(), std::mt19937(1));
  const auto start = std::chrono::steady_clock::now();
  const Components c = ConnectedComponents(boxes, {});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(c.count, 10);
  for (const auto& m : c.members) EXPECT_EQ(m.size(), 10000u);
  EXPECT_LT(seconds, 10.0);  // an all-pairs comparison would take minutes
  std::cout << "100k boxes: " << seconds << " s\n";
}

TEST(ChartPolygon, InitialBoxIsClippedToTheBall) {
  const double r = 0.4;
  atlas::ChartPolytope box(2, r);
  const std::vector<Eigen::Vector2d> p = ChartPolygon(box, r);
  ASSERT_GE(p.size(), 40u);  // the disc's 48-gon
  double area = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    EXPECT_LE(p[i].norm(), r * (1 + 1e-9));
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& b = p[(i + 1) % p.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  area /= 2;
  EXPECT_GT(area, 0);  // counter-clockwise
  EXPECT_NEAR(area, 0.5 * 48 * r * r * std::sin(2 * M_PI / 48), 1e-9);

  atlas::ChartPolytope cut(2, r);
  cut.Cut(Eigen::Vector2d(1, 0), 0.1, 1);  // t_x <= 0.1
  for (const Eigen::Vector2d& q : ChartPolygon(cut, r)) EXPECT_LE(q.x(), 0.1 + 1e-12);
}

double SignedVolume(const Mesh& m) {
  double v = 0;
  for (size_t f = 0; f < m.face_count(); ++f) {
    const Eigen::Vector3d a = m.positions[m.indices[m.face_start[f]]].cast<double>();
    for (uint32_t k = 1; k + 1 < m.face_size(f); ++k) {
      const Eigen::Vector3d b = m.positions[m.indices[m.face_start[f] + k]].cast<double>();
      const Eigen::Vector3d c = m.positions[m.indices[m.face_start[f] + k + 1]].cast<double>();
      v += a.dot(b.cross(c)) / 6;
    }
  }
  return v;
}

TEST(Mesh, CuboidsAreClosedOutwardSolidsEvenWhenFlat) {
  Scene s;
  s.AddPart("boxes", kBoxColour, 0.5);
  s.cuboids.push_back({{0, 0, 0}, {1, 2, 3}, 0, std::nullopt});
  s.cuboids.push_back({{2, 0, 0}, {3, 1, 0}, 0, Rgb{1, 0, 0}});  // flat in z
  const Mesh m = MeshFromScene(s, {.min_side = 0.01});
  EXPECT_EQ(m.positions.size(), 16u);
  EXPECT_EQ(m.face_count(), 12u);
  for (size_t f = 0; f < m.face_count(); ++f) EXPECT_EQ(m.face_size(f), 4u);
  EXPECT_NEAR(SignedVolume(m), 6 + 0.01, 1e-5);  // positive: faces point outwards
  EXPECT_EQ(m.colours[8][0], 255);
  EXPECT_EQ(m.colours[0][3], 128);
}

TEST(Mesh, TubesFollowThePolylineAtTheRadius) {
  Scene s;
  s.AddPart("path", kPathColour);
  Scene::Polyline l{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 1, 1}, {2, 2, 2}}, 0};
  s.polylines.push_back(l);
  const Mesh m = MeshFromScene(s, {.tube_radius = 0.05, .tube_sides = 6});
  EXPECT_EQ(m.positions.size(), 5u * 6);  // the repeated point is dropped
  EXPECT_EQ(m.face_count(), 4u * 6);
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {2, 2, 2}};
  for (size_t ring = 0; ring < pts.size(); ++ring)
    for (int j = 0; j < 6; ++j)
      EXPECT_NEAR((m.positions[ring * 6 + j].cast<double>() - pts[ring]).norm(), 0.05, 1e-6);
}

uint32_t U32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

TEST(Glb, HeaderChunksAndAccessorsAreConsistent) {
  Scene s;
  s.AddPart("boxes", kBoxColour, 0.5);
  for (int k = 0; k < 5; ++k)
    s.cuboids.push_back({{k * 1.0, 0, -1}, {k + 0.5, 1, 2}, 0, std::nullopt});
  s.polygons.push_back(
      {{{0, 0, 5}, {1, 0, 5}, {1, 1, 5}, {0, 1, 5.5}, {-0.5, 0.5, 5}}, 0, std::nullopt});
  const Mesh mesh = MeshFromScene(s);
  const std::string glb = GlbBytes(mesh, "test");
  ASSERT_GE(glb.size(), 28u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  EXPECT_EQ(U32(glb, 4), 2u);
  EXPECT_EQ(U32(glb, 8), glb.size());
  const uint32_t json_length = U32(glb, 12);
  EXPECT_EQ(U32(glb, 16), 0x4E4F534Au);
  EXPECT_EQ(json_length % 4, 0u);
  const nlohmann::json j = nlohmann::json::parse(glb.substr(20, json_length));
  const size_t bin_at = 20 + json_length;
  const uint32_t bin_length = U32(glb, bin_at);
  EXPECT_EQ(U32(glb, bin_at + 4), 0x004E4942u);
  EXPECT_EQ(bin_at + 8 + bin_length, glb.size());
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_LE(j["buffers"][0]["byteLength"].get<size_t>(), bin_length);
  const auto& acc = j["accessors"];
  EXPECT_EQ(acc[0]["count"], 5 * 8 + 5);
  EXPECT_EQ(acc[2]["count"], 3 * (5 * 12 + 3));
  EXPECT_EQ(acc[0]["min"], (nlohmann::json{-0.5, 0.0, -1.0}));
  EXPECT_EQ(acc[0]["max"], (nlohmann::json{4.5, 1.0, 5.5}));
  for (const auto& view : j["bufferViews"])
    EXPECT_LE(view["byteOffset"].get<size_t>() + view["byteLength"].get<size_t>(), bin_length);
  // Every index refers to a vertex.
  const size_t index_at = bin_at + 8 + j["bufferViews"][2]["byteOffset"].get<size_t>();
  for (int i = 0; i < acc[2]["count"].get<int>(); ++i) EXPECT_LT(U32(glb, index_at + 4 * i), 45u);
}

TEST(Gcl, ObjectsAreBalancedWithOneOffPerBox) {
  Scene s;
  s.axes = {"a", "b", "c"};
  s.AddPart("boxes", kBoxColour, 0.6);
  s.AddPart("edges", kStartTree);
  for (int k = 0; k < 4; ++k)
    s.cuboids.push_back({{k * 1.0, 0, 0}, {k + 0.5, 1, 1}, 0, Rgb{0.1, 0.2, 0.3}});
  s.polylines.push_back({{{0, 0, 0}, {1, 1, 1}, {2, 1, 0}}, 1});
  const std::string gcl = GclText(s, "my-plot", "cuik plot3d x.sol a b c");
  int parens = 0, braces = 0;
  for (char c : gcl) {
    parens += c == '(' ? 1 : c == ')' ? -1 : 0;
    braces += c == '{' ? 1 : c == '}' ? -1 : 0;
    ASSERT_GE(parens, 0);
    ASSERT_GE(braces, 0);
  }
  EXPECT_EQ(parens, 0);
  EXPECT_EQ(braces, 0);
  auto count = [&](const std::string& what) {
    int n = 0;
    for (size_t at = gcl.find(what); at != std::string::npos; at = gcl.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("{OFF\n  8 6 12\n"), 4);
  EXPECT_EQ(count("{VECT\n  1 3 1\n"), 1);
  EXPECT_EQ(count("(geometry sol_my_plot_0 { LIST"), 1);
  EXPECT_EQ(count("(geometry sol_my_plot_1 { LIST"), 1);
  EXPECT_EQ(count("(merge-ap sol_my_plot_"), 2);
  EXPECT_EQ(count("(progn"), 1);
  EXPECT_EQ(count("# Generated by: cuik plot3d x.sol a b c"), 1);
}

}  // namespace
}  // namespace cuik::plot
