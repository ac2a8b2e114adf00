// `cuik plot`, `plot3d`, `plot-atlas`, `plot-tree`, `plot-path` and `sort` run as a user runs
// them; their files are checked with independent readers: Python's XML parser for SVG, cairo's
// PNG decoder, `assimp info` (Debian's assimp-utils) for PLY/OBJ/OFF/glTF.
#include <cairo.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "../cli/cli_support.h"
#include "atlas/atlas_format.h"
#include "io/file_text.h"
#include "io/sol_format.h"
#include "plan/path_format.h"
#include "plan/tree_format.h"
#include "plot/atlas_scene.h"

namespace cuik {
namespace {

// Runs a shell command, returning its output (stdout and stderr) and exit code.
CommandRun Shell(const std::string& command) {
  CommandRun r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `assimp info -r` (raw import: faces as written): {vertices, faces}, or {-1, -1} on failure.
std::pair<long, long> AssimpCounts(const std::string& file) {
  const CommandRun r = Shell("assimp info '" + file + "' -r");
  std::smatch v, f;
  if (r.exit_code != 0 || !std::regex_search(r.output, v, std::regex(R"(Vertices:\s+(\d+))")) ||
      !std::regex_search(r.output, f, std::regex(R"(Faces:\s+(\d+))"))) {
    ADD_FAILURE() << "assimp could not read " << file << ":\n" << r.output;
    return {-1, -1};
  }
  return {std::stol(v[1]), std::stol(f[1])};
}

bool HaveAssimp() { return Shell("command -v assimp").exit_code == 0; }

std::string Read(const std::string& path) { return ReadTextFile(path, 1ULL << 30); }

class PlotCliTest : public CliTest {
 protected:
  // Seven boxes over (a, b, c, d) in two clusters, as the original's .sol lines.
  std::string BoxFile() {
    std::string text = "SOLUTIONS (to input file t.cuik):\n\n";
    for (int k = 0; k < 7; ++k) {
      const double x = k < 4 ? 0.1 * k : 2 + 0.1 * k;
      text += "  " + std::to_string(k + 1) + " (err:0 tm:0):{ 4 a[" + std::to_string(x) + "," +
              std::to_string(x + 0.1) + "] b[" + std::to_string(-x) + "," +
              std::to_string(-x + 0.05) + "] c[0,0.5] d[1,1] }\n";
    }
    return Write("t.sol", text);
  }
  // Python's ElementTree counts: rect.box, rect.colourbar, text elements (fails on bad XML).
  std::string SvgCounts(const std::string& svg) {
    const CommandRun r = Shell(
        "python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
        "s = '{http://www.w3.org/2000/svg}'; rs = list(r.iter(s + 'rect')); "
        "print(r.tag == s + 'svg', sum(e.get('class') == 'box' for e in rs), "
        "sum(e.get('class') == 'colourbar' for e in rs), len(list(r.iter(s + 'text'))))\" '" +
        svg + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  }
};

TEST_F(PlotCliTest, SvgIsWellFormedWithOneRectanglePerBox) {
  const std::string sol = BoxFile();
  const std::string svg = (dir_ / "t.svg").string();
  CommandRun r = Cuik("plot " + sol + " a b --out " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream counts(SvgCounts(svg));
  std::string is_svg;
  int boxes = 0, bar = 0, texts = 0;
  counts >> is_svg >> boxes >> bar >> texts;
  EXPECT_EQ(is_svg, "True");
  EXPECT_EQ(boxes, 7);
  EXPECT_EQ(bar, 0);
  EXPECT_GE(texts, 2 + 6);  // axis names and ticks
  const std::string text = Read(svg);
  EXPECT_NE(text.find(">a</text>"), std::string::npos);
  EXPECT_NE(text.find(">b</text>"), std::string::npos);

  // By index, with a cost colouring: a colour bar, and boxes of different colours.
  std::string costs;
  for (int k = 0; k < 7; ++k) costs += std::to_string(k * k) + "\n";
  const std::string cost = Write("t.cost", costs);
  r = Cuik("plot " + sol + " 1 3 --cost " + cost + " --out " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  counts.clear();
  counts.str(SvgCounts(svg));
  counts >> is_svg >> boxes >> bar >> texts;
  EXPECT_EQ(boxes, 7);
  EXPECT_EQ(bar, 64);
  std::set<std::string> fills;
  const std::string t2 = Read(svg);
  const std::regex fill(R"re(class="box" fill="(#[0-9a-f]{6})")re");
  for (auto it = std::sregex_iterator(t2.begin(), t2.end(), fill); it != std::sregex_iterator();
       ++it)
    fills.insert((*it)[1]);
  EXPECT_EQ(fills.size(), 7u);
}

TEST_F(PlotCliTest, BadInputsAreReportedNotCrashed) {
  const std::string sol = BoxFile();
  CommandRun r = Cuik("plot " + sol + " a nope");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no variable 'nope'"), std::string::npos) << r.output;
  r = Cuik("plot " + sol + " 1 9");
  EXPECT_EQ(r.exit_code, 2);
  r = Cuik("plot " + sol + " 1 2 --cost " + Write("bad.cost", "1\n2\nx3\n"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("bad.cost:3:1"), std::string::npos) << r.output;
  r = Cuik("plot3d " + sol + " 1 2 3 --out " + (dir_ / "t.xyz").string());
  EXPECT_EQ(r.exit_code, 2);
  r = Cuik("plot " + Write("empty.sol", "nothing here\n") + " 1 2");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(PlotCliTest, PngHasTheSizeAndShowsTheBoxes) {
  const std::string sol = BoxFile();
  const std::string png = (dir_ / "t.png").string();
  const CommandRun r = Cuik("plot " + sol + " a b --width 640 --height 480 --out " + png);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string bytes = Read(png);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  auto be32 = [&](size_t at) {
    return (uint32_t(uint8_t(bytes[at])) << 24) | (uint32_t(uint8_t(bytes[at + 1])) << 16) |
           (uint32_t(uint8_t(bytes[at + 2])) << 8) | uint8_t(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), 640u);
  EXPECT_EQ(be32(20), 480u);

  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_width(image), 640);
  ASSERT_EQ(cairo_image_surface_get_height(image), 480);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  long bluish = 0, dark = 0;
  for (int y = 0; y < 480; ++y)
    for (int x = 0; x < 640; ++x) {
      const unsigned char* p = data + y * stride + 4 * x;  // B, G, R, A
      if (p[0] > p[2] + 40 && p[0] < 245) ++bluish;        // the boxes' steel blue, blended
      if (p[0] < 80 && p[1] < 80 && p[2] < 80) ++dark;     // frame, ticks, text
    }
  cairo_surface_destroy(image);
  EXPECT_GT(bluish, 500);
  EXPECT_GT(dark, 200);
}

TEST_F(PlotCliTest, ColourByAVariableAndShaded3dViews) {
  const std::string sol = BoxFile();
  const std::string svg = (dir_ / "c.svg").string();
  CommandRun r = Cuik("plot " + sol + " a c --colour-by b --out " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream counts(SvgCounts(svg));
  std::string is_svg;
  int boxes = 0, bar = 0;
  counts >> is_svg >> boxes >> bar;
  EXPECT_EQ(boxes, 7);
  EXPECT_EQ(bar, 64);
  EXPECT_NE(Read(svg).find(">b</text>"), std::string::npos);  // the colour bar's caption

  // A 3-D view: one polygon per face of the box meshes (7 boxes x 6 faces), far to near.
  r = Cuik("plot3d " + sol + " a b c --view 30,20 --out " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = Read(svg);
  int polygons = 0;
  for (size_t at = text.find("<polygon class=\"polygon\""); at != std::string::npos;
       at = text.find("<polygon class=\"polygon\"", at + 1))
    ++polygons;
  EXPECT_EQ(polygons, 7 * 6);
  const std::string png = (dir_ / "v.png").string();
  ASSERT_EQ(Cuik("plot3d " + sol + " a b c --view 30,20 --out " + png).exit_code, 0);
  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  const unsigned char* data = cairo_image_surface_get_data(image);
  long coloured = 0;
  for (int y = 0; y < cairo_image_surface_get_height(image); ++y)
    for (int x = 0; x < cairo_image_surface_get_width(image); ++x) {
      const unsigned char* p = data + y * cairo_image_surface_get_stride(image) + 4 * x;
      coloured += p[0] > p[2] + 30;  // shaded steel blue
    }
  cairo_surface_destroy(image);
  EXPECT_GT(coloured, 2000);
  EXPECT_EQ(Cuik("plot " + sol + " a c --colour-by b --cost " + Write("x.cost", "1 2 3 4 5 6 7") +
                 " --out " + svg)
                .exit_code,
            2);
}

TEST_F(PlotCliTest, BoxMeshesAreReadByAssimpWithTheExpectedCounts) {
  if (!HaveAssimp()) GTEST_SKIP() << "assimp-utils not installed (deploy/install-deps.sh)";
  const std::string sol = BoxFile();
  for (const std::string ext : {"ply", "obj", "off"}) {
    const std::string out = (dir_ / ("t." + ext)).string();
    const CommandRun r = Cuik("plot3d " + sol + " a b d --out " + out);  // d is flat: thickened
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // assimp's OBJ importer gives every face its own vertices.
    EXPECT_EQ(AssimpCounts(out), (std::pair<long, long>{ext == "obj" ? 7 * 6 * 4 : 7 * 8, 7 * 6}))
        << ext;
  }
  const std::string glb = (dir_ / "t.glb").string();
  ASSERT_EQ(Cuik("plot3d " + sol + " a b c --out " + glb).exit_code, 0);
  EXPECT_EQ(AssimpCounts(glb), (std::pair<long, long>{7 * 8, 7 * 12}));  // triangles
  // Our own reading of the PLY header agrees.
  const std::string ply = Read((dir_ / "t.ply").string());
  EXPECT_NE(ply.find("element vertex 56\n"), std::string::npos);
  EXPECT_NE(ply.find("element face 42\n"), std::string::npos);
}

TEST_F(PlotCliTest, GclIsBalancedWithOneOffCuboidPerBox) {
  const std::string sol = BoxFile();
  const std::string out = (dir_ / "t.gcl").string();
  ASSERT_EQ(Cuik("plot3d " + sol + " a b c --out " + out).exit_code, 0);
  const std::string gcl = Read(out);
  int depth = 0, min_depth = 0;
  for (char c : gcl) {
    depth += c == '(' || c == '{' ? 1 : c == ')' || c == '}' ? -1 : 0;
    min_depth = std::min(min_depth, depth);
  }
  EXPECT_EQ(depth, 0);
  EXPECT_EQ(min_depth, 0);
  int offs = 0;
  for (size_t at = gcl.find("{OFF\n  8 6 12\n"); at != std::string::npos;
       at = gcl.find("{OFF\n  8 6 12\n", at + 1))
    ++offs;
  EXPECT_EQ(offs, 7);
  EXPECT_NE(gcl.find("(geometry sol_t_0 { LIST"), std::string::npos);
  EXPECT_NE(gcl.find("(merge-ap sol_t_0"), std::string::npos);
}

// Two regular charts of a 2-D manifold in R^3 and a singular one.
atlas::Atlas SmallAtlas() {
  atlas::ChartSettings settings;
  settings.k = 2;
  settings.radius = 0.4;
  atlas::Atlas a(3, settings, atlas::Topology());
  for (int c = 0; c < 3; ++c) {
    atlas::Chart chart;
    chart.frame.centre = Eigen::Vector3d(0.5 * c, 0, 0.1 * c);
    chart.frame.tangent = Eigen::MatrixXd::Zero(3, 2);
    chart.frame.tangent(0, 0) = chart.frame.tangent(1, 1) = 1;
    chart.frame.rows = {0};
    chart.polytope = atlas::ChartPolytope(2, settings.radius);
    if (c == 0) chart.polytope.Cut(Eigen::Vector2d(1, 0), 0.25, 1);
    chart.frontier = c == 1;
    chart.singular = c == 2;
    if (c == 2) chart.polytope = atlas::ChartPolytope();
    a.RestoreChart(chart);
  }
  return a;
}

TEST_F(PlotCliTest, AtlasChartsBecomePolygons) {
  const atlas::Atlas a = SmallAtlas();
  const std::string file = Write("m.atlas", atlas::AtlasText(a, {"p", "q", "r"}));
  const size_t n0 = plot::ChartPolygon(a.chart(0).polytope, 0.4).size();
  const size_t n1 = plot::ChartPolygon(a.chart(1).polytope, 0.4).size();
  ASSERT_GE(n0, 3u);
  const std::string gcl = (dir_ / "m.gcl").string();
  CommandRun r = Cuik("plot-atlas " + file + " p q r --out " + gcl);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = Read(gcl);
  EXPECT_NE(text.find("{OFF\n  " + std::to_string(n0) + " 1 " + std::to_string(n0)),
            std::string::npos);
  EXPECT_EQ(std::count(text.begin(), text.end(), '('), std::count(text.begin(), text.end(), ')'));
  const std::string svg = (dir_ / "m.svg").string();
  ASSERT_EQ(Cuik("plot-atlas " + file + " 1 2 3 --out " + svg).exit_code, 0);
  EXPECT_NE(SvgCounts(svg).find("True"), std::string::npos);
  if (!HaveAssimp()) GTEST_SKIP() << "assimp-utils not installed";
  const std::string ply = (dir_ / "m.ply").string();
  r = Cuik("plot-atlas " + file + " p q r --out " + ply);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Two polygons; the singular chart is a cross of two tubes of 2 rings of 6 vertices.
  EXPECT_EQ(AssimpCounts(ply), (std::pair<long, long>{long(n0 + n1) + 2 * 12, 2 + 2 * 6}));
}

// `cuik atlas` on the examples (started at their first reference point), then plotted: one
// polygon per chart of the welding robot's surface, one tube per chart of its curve.
TEST_F(PlotCliTest, AtlasesOfTheWeldingExamples) {
  if (!HaveAssimp()) GTEST_SKIP() << "assimp-utils not installed";
  std::ifstream json(std::string(CUIK_SOURCE_DIR) + "/examples/expected.json");
  const nlohmann::ordered_json expected = nlohmann::ordered_json::parse(json);
  for (const auto& [name, faces_per_chart] :
       {std::pair<std::string, int>{"welding2D", 1}, {"welding1D", 6}}) {
    const std::string base = CopyExample(name);
    std::string links;
    for (const auto& example : expected)  // one object per example
      if (example["file"].get<std::string>().ends_with(name + ".cuik"))
        for (const auto& [var, value] : example["reference_points"][0].items())
          links += value.dump() + " ";
    ASSERT_FALSE(links.empty()) << name;
    Write(name + ".links", links + "\n");
    CommandRun r = Cuik("atlas " + base);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::smatch charts;
    ASSERT_TRUE(std::regex_search(r.output, charts, std::regex(R"(charts: (\d+))"))) << r.output;
    const long n = std::stol(charts[1]);
    const std::string ply = base + ".ply";
    r = Cuik("plot-atlas " + base + ".atlas x u1_x u2_y --out " + ply);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(AssimpCounts(ply).second, n * faces_per_chart) << name;
  }
}

TEST_F(PlotCliTest, TreeEdgesAndPathTubes) {
  plan::SearchTree tree;
  for (int i = 0; i < 9; ++i) {
    plan::TreeNode n;
    n.x = Eigen::Vector4d(i, std::sin(i), std::cos(i), 0.5 * i);
    n.tree = i < 5 ? 0 : 1;
    n.parent = i == 0 || i == 5 ? -1 : i - 1;
    tree.nodes.push_back(n);
  }
  const std::string rrt = Write("p.rrt", plan::TreeFileText(tree, {"w", "x", "y", "z"}));
  std::vector<std::vector<double>> points;
  for (int i = 0; i < 10; ++i) points.push_back({0.1 * i, 0.01 * i * i, 1, -0.2 * i});
  const std::string path = Write("p_path.sol", plan::PathFileText(points));
  CommandRun r = Cuik("plot-tree " + rrt + " x y z --out " + (dir_ / "tree.gcl").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int vects = 0;
  const std::string gcl = Read((dir_ / "tree.gcl").string());
  for (size_t at = gcl.find("{VECT"); at != std::string::npos; at = gcl.find("{VECT", at + 1))
    ++vects;
  EXPECT_EQ(vects, 7);                                          // 9 nodes, 2 roots
  EXPECT_NE(gcl.find("(geometry sol_p_1"), std::string::npos);  // the goal tree
  // Variables of a path come from the problem's system variables when --problem names it.
  const std::string cuik =
      Write("p.cuik",
            "[SYSTEM VARS]\n s1 : [-5,5]\n s2 : [-5,5]\n s3 : [-5,5]\n s4 : [-5,5]\n"
            "[SYSTEM EQS]\n s1 + s2 + s3 + s4 = 1;\n");
  r = Cuik("plot-path " + path + " s1 s2 s4 --problem " + cuik + " --out " +
           (dir_ / "path.svg").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(Read((dir_ / "path.svg").string()).find(">s2</text>"), std::string::npos);
  EXPECT_EQ(Cuik("plot-path " + path + " s1 s2 s4 --out " + (dir_ / "x.svg").string()).exit_code,
            2);  // no names
  if (!HaveAssimp()) GTEST_SKIP() << "assimp-utils not installed";
  const std::string obj = (dir_ / "tree.obj").string();
  ASSERT_EQ(Cuik("plot-tree " + rrt + " 2 3 4 --out " + obj).exit_code, 0);
  EXPECT_EQ(AssimpCounts(obj), (std::pair<long, long>{7 * 6 * 4, 7 * 6}));  // per-face vertices
  const std::string obj_text = Read(obj);
  std::istringstream obj_lines(obj_text);
  int v_lines = 0, f_lines = 0;
  for (std::string line; std::getline(obj_lines, line);)
    v_lines += line.rfind("v ", 0) == 0, f_lines += line.rfind("f ", 0) == 0;
  EXPECT_EQ(v_lines, 7 * 12);
  EXPECT_EQ(f_lines, 7 * 6);
  const std::string off = (dir_ / "path.off").string();
  ASSERT_EQ(Cuik("plot-path " + path + " 1 2 4 --out " + off).exit_code, 0);
  EXPECT_EQ(AssimpCounts(off), (std::pair<long, long>{10 * 6, 9 * 6}));
  const std::string glb = (dir_ / "path.glb").string();
  ASSERT_EQ(Cuik("plot-path " + path + " 1 2 4 --out " + glb).exit_code, 0);
  EXPECT_EQ(AssimpCounts(glb), (std::pair<long, long>{10 * 6, 9 * 12}));
}

// Sign of cross(D - P, Q - P) at a box centre of the four-bar: its assembly mode.
int AssemblyMode(const SolFileBox& b) {
  const std::vector<double> c = Center(b.box);
  const double px = c[0], py = c[1];                  // P = a·u, a = 1
  const double qx = 3 + 2.4 * c[4], qy = 2.4 * c[5];  // Q = D + c·w
  return (3 - px) * (qy - py) - (0 - py) * (qx - px) > 0 ? 1 : -1;
}

TEST_F(PlotCliTest, SortFindsTheTwoAssemblyModesOfTheFourBar) {
  const std::string base = CopyExample("fourbar");
  CommandRun r = Cuik("solve " + base);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<SolFileBox> all = ReadSolFile(base + ".sol");
  ASSERT_GT(all.size(), 50u);
  r = Cuik("sort " + base + ".sol");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(all.size()) + " boxes, 2 connected components"),
            std::string::npos)
      << r.output;
  size_t total = 0;
  std::set<int> modes;
  for (int k = 1; k <= 2; ++k) {
    const std::vector<SolFileBox> part = ReadSolFile(base + "_" + std::to_string(k) + ".sol");
    ASSERT_FALSE(part.empty());
    total += part.size();
    const int mode = AssemblyMode(part[0]);
    for (const SolFileBox& b : part) EXPECT_EQ(AssemblyMode(b), mode);
    modes.insert(mode);
    EXPECT_EQ(part[0].names[0], "u_x");  // names are kept, so the parts can be plotted by name
  }
  EXPECT_EQ(total, all.size());
  EXPECT_EQ(modes.size(), 2u);
  EXPECT_FALSE(fs::exists(base + "_3.sol"));
  EXPECT_EQ(Cuik("plot " + base + "_1.sol u_x u_y --out " + (dir_ / "m1.svg").string()).exit_code,
            0);
}

TEST_F(PlotCliTest, SortWrapsCircularVariables) {
  // q is declared circular in the echoed problem; the arc near -pi meets the arc near +pi.
  std::string text =
      "[SYSTEM VARS]\n q ~ [-pi,pi]\n x : [0,10]\n\nSOLUTIONS (to input file t.cuik):\n\n";
  int k = 0;
  auto add = [&](double q0, double q1, double x0, double x1) {
    char line[256];
    std::snprintf(line, sizeof line, "%d (err:0 tm:0):{ 2 q[%.12g,%.12g] x[%g,%g] }\n", ++k, q0, q1,
                  x0, x1);
    text += line;
  };
  for (double q = -M_PI; q < -2.5; q += 0.1) add(q, q + 0.1, 0, 1);
  for (double q = 2.5; q < M_PI - 1e-9; q += 0.1) add(q, std::min(q + 0.1, M_PI), 0, 1);
  add(0, 0.1, 5, 6);
  const std::string sol = Write("w.sol", text);
  CommandRun r = Cuik("sort " + sol);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(std::to_string(k) + " boxes, 2 connected components"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("circular variables: q"), std::string::npos) << r.output;
  EXPECT_EQ(ReadSolFile((dir_ / "w_1.sol").string()).size(), size_t(k - 1));
  r = Cuik("sort " + sol + " --no-circular");
  EXPECT_NE(r.output.find("3 connected components"), std::string::npos) << r.output;
  r = Cuik("sort " + sol + " --no-circular --circular 1");
  EXPECT_NE(r.output.find("2 connected components"), std::string::npos) << r.output;
  // The component files hold exactly the input's intervals.
  const std::vector<SolFileBox> in = ReadSolFile(sol),
                                part = ReadSolFile((dir_ / "w_2.sol").string());
  ASSERT_EQ(part.size(), 1u);
  EXPECT_EQ(part[0].box[0].lo, in.back().box[0].lo);
  EXPECT_EQ(part[0].box[1].hi, in.back().box[1].hi);
}

}  // namespace
}  // namespace cuik
