#include "atlas/atlas_format.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstdlib>

#include "diag/diagnostic.h"

namespace cuik::atlas {
namespace {

void AppendNumbers(std::string& out, const double* v, int n) {
  for (int i = 0; i < n; ++i) out += fmt::format(" {:.17g}", v[i]);
  out += '\n';
}

// Whitespace-separated tokens with their positions; `%` starts a comment to the end of line.
class Tokens {
 public:
  Tokens(const std::string& text, std::string file) : text_(text), file_(std::move(file)) {}

  std::string Word() {
    Skip();
    if (pos_ >= text_.size()) Fail("unexpected end of file");
    start_line_ = line_;
    start_column_ = column_;
    const size_t begin = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) Advance();
    return text_.substr(begin, pos_ - begin);
  }
  void Expect(const std::string& word) {
    const std::string w = Word();
    if (w != word) Fail("expected '" + word + "', found '" + w + "'");
  }
  double Number() {
    const std::string w = Word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (w.empty() || *end != '\0') Fail("expected a number, found '" + w + "'");
    return v;
  }
  int Integer(int lo, int hi) {
    const std::string w = Word();
    int v = 0;
    const auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || ptr != w.data() + w.size()) Fail("expected an integer, found '" + w + "'");
    if (v < lo || v > hi) Fail(fmt::format("{} is out of range [{}, {}]", v, lo, hi));
    return v;
  }
  uint64_t Unsigned() {
    const std::string w = Word();
    uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || ptr != w.data() + w.size()) Fail("expected an unsigned integer, found '" + w + "'");
    return v;
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError({file_, start_line_, start_column_}, what);
  }
  bool AtEnd() {
    Skip();
    return pos_ >= text_.size();
  }

 private:
  void Advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }
  void Skip() {
    while (pos_ < text_.size()) {
      if (text_[pos_] == '%') {
        while (pos_ < text_.size() && text_[pos_] != '\n') Advance();
      } else if (std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        Advance();
      } else {
        break;
      }
    }
  }

  const std::string& text_;
  std::string file_;
  size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  int start_line_ = 1;
  int start_column_ = 1;
};

constexpr int kMaxCount = 100000000;

// The sampled representation's border points and sampling state (docs/atlas-format.md).
void AppendBorder(std::string& out, const ChartPolytope& p) {
  const ChartPolytope::Sampling& s = p.sampling();
  out += fmt::format(" border closed {} seed {} draws {} points {}\n", int{s.closed}, s.seed, s.draws,
                     p.vertices().size());
  for (const ChartPolytope::Vertex& v : p.vertices()) {
    out += fmt::format("  point {}", int{v.expandable});
    AppendNumbers(out, v.t.data(), p.dim());
  }
}

ChartPolytope ReadBorder(Tokens& in, int k, double radius, std::vector<ChartPolytope::Face> faces) {
  ChartPolytope::Sampling s;
  in.Expect("closed");
  s.closed = in.Integer(0, 1) == 1;
  in.Expect("seed");
  s.seed = in.Unsigned();
  in.Expect("draws");
  s.draws = in.Unsigned();
  in.Expect("points");
  std::vector<ChartPolytope::Vertex> points(in.Integer(0, kMaxCount));
  for (ChartPolytope::Vertex& v : points) {
    in.Expect("point");
    v.expandable = in.Integer(0, 1) == 1;
    v.t.resize(k);
    for (int i = 0; i < k; ++i) v.t(i) = in.Number();
  }
  return ChartPolytope::FromSampled(k, radius, std::move(faces), std::move(points), s);
}

}  // namespace

std::string AtlasText(const Atlas& atlas, const std::vector<std::string>& variables,
                      const NearSingularFlags* near) {
  const ChartSettings& s = atlas.settings();
  const int m = atlas.ambient_dim();
  const int k = atlas.dim();
  std::string out = "% Cuik atlas: charts of a k-manifold in R^m (docs/atlas-format.md)\n";
  out += fmt::format("CUIK_ATLAS 1\nambient {} manifold {}\n", m, k);
  out += fmt::format("settings R {:.17g} E {:.17g} CE {:.17g} EPSILON {:.17g}\n", s.radius,
                     s.error, s.curvature, s.epsilon);
  out += fmt::format("variables {}", variables.size());
  for (const std::string& v : variables) out += " " + v;
  // Only atlases with angles of period 2 pi have the line: the others are written as before.
  if (atlas.topology().any()) {
    out += fmt::format("\ncircular {}", atlas.topology().indices().size());
    for (int i : atlas.topology().indices()) out += fmt::format(" {}", i);
  }
  out += fmt::format("\ncharts {}\n", atlas.size());
  for (int id = 0; id < atlas.size(); ++id) {
    const Chart& c = atlas.chart(id);
    const bool open = !c.singular && c.polytope.open();
    out += fmt::format("chart {} parent {} open {} frontier {} singular {}\n", id, c.parent,
                       int{open}, int{c.frontier}, int{c.singular});
    out += " centre";
    AppendNumbers(out, c.frame.centre.data(), m);
    for (int j = 0; j < k; ++j) {
      out += " tangent";
      AppendNumbers(out, c.frame.tangent.col(j).data(), m);
    }
    out += fmt::format(" rows {}", c.frame.rows.size());
    for (int r : c.frame.rows) out += fmt::format(" {}", r);
    out += fmt::format("\n neighbours {}", c.neighbours.size());
    for (int n : c.neighbours) out += fmt::format(" {}", n);
    out += fmt::format("\n faces {}\n", c.polytope.faces().size());
    for (const ChartPolytope::Face& f : c.polytope.faces()) {
      out += fmt::format("  face {:.17g} {}", f.offset, f.neighbour);
      AppendNumbers(out, f.normal.data(), k);
    }
    if (c.polytope.sampled()) {
      AppendBorder(out, c.polytope);
      continue;
    }
    out += fmt::format(" vertices {}\n", c.polytope.vertices().size());
    for (const ChartPolytope::Vertex& v : c.polytope.vertices()) {
      out += fmt::format("  vertex {} {}", int{v.expandable}, v.faces.size());
      for (int f : v.faces) out += fmt::format(" {}", f);
      AppendNumbers(out, v.t.data(), k);
    }
  }
  if (near) {
    out += fmt::format("near_singular margin {:.17g} inputs {}", near->margin, near->inputs.size());
    for (const std::string& name : near->inputs) out += " " + name;
    out += fmt::format(" charts {}", near->charts.size());
    for (int id : near->charts) out += fmt::format(" {}", id);
    out += '\n';
  }
  out += "end\n";
  return out;
}

AtlasFile ParseAtlasText(const std::string& text, const std::string& file) {
  Tokens in(text, file);
  in.Expect("CUIK_ATLAS");
  in.Integer(1, 1);
  in.Expect("ambient");
  const int m = in.Integer(1, kMaxCount);
  in.Expect("manifold");
  ChartSettings s;
  s.k = in.Integer(1, m);
  in.Expect("settings");
  in.Expect("R");
  s.radius = in.Number();
  in.Expect("E");
  s.error = in.Number();
  in.Expect("CE");
  s.curvature = in.Number();
  in.Expect("EPSILON");
  s.epsilon = in.Number();
  in.Expect("variables");
  const int nv = in.Integer(0, kMaxCount);
  if (nv != m && nv != 0) in.Fail(fmt::format("{} variable names for {} coordinates", nv, m));
  std::vector<std::string> variables;
  for (int i = 0; i < nv; ++i) variables.push_back(in.Word());
  std::vector<bool> circular(m, false);
  std::string word = in.Word();
  if (word == "circular") {
    const int nc = in.Integer(0, m);
    int previous = -1;
    for (int i = 0; i < nc; ++i) {
      const int c = in.Integer(0, m - 1);
      if (c <= previous) in.Fail("circular coordinates must increase");
      circular[c] = true;
      previous = c;
    }
    word = in.Word();
  }
  if (word != "charts") in.Fail("expected 'charts', found '" + word + "'");
  AtlasFile result{std::move(variables), Atlas(m, s, Topology(circular)), std::nullopt};
  const int n = in.Integer(0, kMaxCount);
  const int k = s.k;
  for (int id = 0; id < n; ++id) {
    Chart c;
    in.Expect("chart");
    if (in.Integer(0, kMaxCount) != id) in.Fail(fmt::format("expected chart {}", id));
    in.Expect("parent");
    c.parent = in.Integer(-1, n - 1);
    in.Expect("open");
    in.Integer(0, 1);  // derived from the polytope
    in.Expect("frontier");
    c.frontier = in.Integer(0, 1) == 1;
    in.Expect("singular");
    c.singular = in.Integer(0, 1) == 1;
    in.Expect("centre");
    c.frame.centre.resize(m);
    for (int i = 0; i < m; ++i) c.frame.centre(i) = in.Number();
    c.frame.tangent.resize(m, k);
    for (int j = 0; j < k; ++j) {
      in.Expect("tangent");
      for (int i = 0; i < m; ++i) c.frame.tangent(i, j) = in.Number();
    }
    in.Expect("rows");
    const int nr = in.Integer(0, m);
    for (int i = 0; i < nr; ++i) c.frame.rows.push_back(in.Integer(0, kMaxCount));
    in.Expect("neighbours");
    const int nn = in.Integer(0, n);
    for (int i = 0; i < nn; ++i) c.neighbours.push_back(in.Integer(0, n - 1));
    in.Expect("faces");
    std::vector<ChartPolytope::Face> faces(in.Integer(0, kMaxCount));
    for (ChartPolytope::Face& f : faces) {
      in.Expect("face");
      f.offset = in.Number();
      f.neighbour = in.Integer(-1, n - 1);
      f.normal.resize(k);
      for (int i = 0; i < k; ++i) f.normal(i) = in.Number();
    }
    const std::string kind = in.Word();
    if (kind == "border") {
      ChartPolytope p = ReadBorder(in, k, s.radius, std::move(faces));
      if (!c.singular) c.polytope = std::move(p);
      result.atlas.RestoreChart(std::move(c));
      continue;
    }
    if (kind != "vertices") in.Fail("expected 'vertices' or 'border', found '" + kind + "'");
    std::vector<ChartPolytope::Vertex> vertices(in.Integer(0, kMaxCount));
    for (ChartPolytope::Vertex& v : vertices) {
      in.Expect("vertex");
      v.expandable = in.Integer(0, 1) == 1;
      const int nf = in.Integer(0, static_cast<int>(faces.size()));
      for (int i = 0; i < nf; ++i) v.faces.push_back(in.Integer(0, static_cast<int>(faces.size()) - 1));
      v.t.resize(k);
      for (int i = 0; i < k; ++i) v.t(i) = in.Number();
    }
    if (!c.singular) c.polytope = ChartPolytope(k, s.radius, std::move(faces), std::move(vertices));
    result.atlas.RestoreChart(std::move(c));
  }
  word = in.Word();
  if (word == "near_singular") {
    NearSingularFlags near;
    in.Expect("margin");
    near.margin = in.Number();
    in.Expect("inputs");
    const int ni = in.Integer(1, m);
    for (int i = 0; i < ni; ++i) near.inputs.push_back(in.Word());
    in.Expect("charts");
    const int nc = in.Integer(0, n);
    for (int i = 0; i < nc; ++i) {
      near.charts.push_back(in.Integer(0, n - 1));
      if (i > 0 && near.charts[i] <= near.charts[i - 1]) in.Fail("near-singular chart ids must increase");
    }
    result.near_singular = std::move(near);
    word = in.Word();
  }
  if (word != "end") in.Fail("expected 'end', found '" + word + "'");
  if (!in.AtEnd()) in.Fail("text after 'end'");
  return result;
}

}  // namespace cuik::atlas
