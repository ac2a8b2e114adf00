#include "io/sol_format.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <sstream>

#include "diag/diagnostic.h"
#include "expr/cuik_writer.h"
#include "io/file_text.h"
#include "param/param_reader.h"
#include "prepare/prepare.h"
#include "solve/local_driver.h"

namespace cuik {

std::vector<int> ReportedVariables(const System& original) {
  std::vector<int> out;
  for (size_t i = 0; i < original.variables.size(); ++i) {
    const VariableKind k = original.variables[i].kind;
    if (k == VariableKind::kSystem || k == VariableKind::kSecondary || k == VariableKind::kCartesian)
      out.push_back(static_cast<int>(i));
  }
  return out;
}

namespace {

double EqualityResidualNorm(const System& system, const std::vector<double>& point) {
  double sum = 0;
  for (const Equation& eq : system.equations) {
    if (!eq.IsEquality() || eq.role == EquationRole::kVelocity) continue;
    const double r = Residual(eq, point);
    sum += r * r;
  }
  return std::sqrt(sum);
}

double CriterionAt(const System& system, const std::vector<double>& point) {
  double v = system.objective_constant;
  for (const Monomial& m : system.objective) {
    Equation wrapper;
    wrapper.terms = {m};
    v += EvaluateLhs(wrapper, point);
  }
  return v;
}

}  // namespace

ReportedBox ReportBox(const System& original, const PreparedSystem& prepared, const SolutionBox& s) {
  return ReportBox(original, ReportedVariables(original), prepared, s);
}

ReportedBox ReportBox(const System& original, const std::vector<int>& reported,
                      const PreparedSystem& prepared, const SolutionBox& s) {
  ReportedBox out;
  const Box full = prepared.map.ToOriginal(s.box);
  const std::vector<double> centre = prepared.map.ToOriginal(Center(s.box));
  out.box.reserve(reported.size());
  for (int v : reported) out.box.push_back(full[v]);
  out.error = EqualityResidualNorm(original, centre);
  if (original.search == SearchOrder::kMinimize) out.criterion = CriterionAt(original, centre);
  out.verified = s.verified;
  out.lp_error = s.lp_error;
  out.seconds = s.seconds;
  return out;
}

namespace {

// printf's "%.<precision>g" without its locale and format-string costs (to_chars is specified to
// print the same characters).
void AppendGeneral(std::string* out, double x, int precision) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, precision);
  out->append(buf, static_cast<size_t>(r.ptr - buf));
}

}  // namespace

void AppendBound(std::string* out, double x, bool lower) {
  if (std::isinf(x)) {
    out->append(x > 0 ? "inf" : "-inf");
    return;
  }
  char buf[64];
  double shifted = x;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const char* end = std::to_chars(buf, buf + sizeof buf, shifted, std::chars_format::general, 12).ptr;
    double back = 0;
    std::from_chars(buf, end, back);
    if (lower ? back <= x : back >= x) {
      out->append(buf, static_cast<size_t>(end - buf));
      return;
    }
    // The 12-digit rounding went inwards: move one unit of the 12th digit outwards and retry.
    const double unit = std::max(std::fabs(x) * 1e-12, 1e-300);
    shifted = lower ? shifted - unit : shifted + unit;
  }
  AppendGeneral(out, x, 17);
}

std::string FormatBound(double x, bool lower) {
  std::string s;
  AppendBound(&s, x, lower);
  return s;
}

void AppendSolBoxLine(std::string* out, const System& original, const std::vector<int>& reported,
                      const ReportedBox& box, int k) {
  if (box.lp_error) out->append("E ");
  out->append(std::to_string(k));
  out->append(" (err:");
  AppendGeneral(out, box.error, 6);
  if (original.search == SearchOrder::kMinimize) {
    out->append(" min:");
    AppendGeneral(out, box.criterion, 6);
  }
  out->append(" tm:");
  AppendGeneral(out, box.seconds, 6);
  out->append("):");
  if (box.verified) out->append("<S> ");
  out->append("{ ");
  out->append(std::to_string(reported.size()));
  for (size_t i = 0; i < reported.size(); ++i) {
    out->push_back(' ');
    out->append(original.variables[reported[i]].name);
    out->push_back('[');
    AppendBound(out, box.box[i].lo, true);
    out->push_back(',');
    AppendBound(out, box.box[i].hi, false);
    out->push_back(']');
  }
  out->append(" }");
}

std::string FormatSolBoxLine(const System& original, const ReportedBox& box, int k) {
  std::string line;
  AppendSolBoxLine(&line, original, ReportedVariables(original), box, k);
  return line;
}

namespace {

void WriteHeader(const SolReport& r, std::ostream& out) {
  const std::string rule(74, '=');
  out << rule << "\nRandom seed: " << r.seed << "\n" << rule << "\n";
  out << "% COMPILATION FLAGS:\n% debug: 0\n% simplex engine: GLPK (Neumaier-Shcherbina safe bounds)\n"
      << "% MPI: 0 (distributed mode via gRPC service)\n% threads: "
      << r.result->statistics.threads << "\n% Lapack: 0 (Eigen)\n% KDTree: 0\n\n";
  out << "% PARAMETERS:\n" << FormatParams(*r.params) << "\n";
  out << r.original->source_text;
  if (!r.original->source_text.empty() && r.original->source_text.back() != '\n') out << '\n';
  out << "\n% SIMPLIFIED SYSTEM\n" << r.prepared->DescribeMapping(*r.original);
  WriteCuik(r.prepared->system, out);
  out << "\nCuik executed in " << r.result->statistics.threads << " processors\n";
  out << "SOLUTIONS (to input file " << r.input_name << "):\n\n";
}

void WriteStatistics(const SolveStatistics& st, std::ostream& out) {
  const double pct = st.solutions ? 100.0 * st.verified / st.solutions : 0.0;
  out << "\nSTATITISTICS FOR Cuik:\n\n";
  out << "Volume of the search space: " << st.search_volume << "\n";
  out << "Volume of the solution space: " << st.solution_volume << "\n";
  out << "Max solution diagonal: " << st.max_solution_diagonal << "\n";
  out << "Number of processors: " << st.threads << "\n";
  out << "User time in the process: " << st.cpu_seconds << " seconds\n";
  out << "Elapsed time: " << st.wall_seconds << " seconds\n";
  out << "Number of processed boxes: " << st.boxes_processed << "\n";
  out << "Max depth: " << st.max_depth << "\n";
  out << "Number of solution boxes: " << st.solutions << " (" << st.verified << " verified) (" << pct
      << "%)\n";
  out << "Number of empty boxes: " << st.empty_boxes << "\n";
  out << "Number of bisected boxes: " << st.bisections << "\n";
  out << "Number of lost boxes: 0\n";
  out << "Number of box reductions: " << st.reductions << "\n";
  out << "Number of errors: " << st.lp_error_boxes << "\n";
  out << "Number of LPs solved: " << st.lps_solved << " (" << st.lp_failures << " failed)\n";
  if (st.stopped_early) out << "Search stopped early (N_SOLUTIONS reached or cancelled)\n";
  out << "\nEND OF THE SOLUTION FILE\n";
}

}  // namespace

std::string SolFileText(const SolReport& r) {
  std::ostringstream head;
  WriteHeader(r, head);
  std::string text = std::move(head).str();
  const std::vector<int> reported = ReportedVariables(*r.original);
  // A box line holds two bounds of at most 18 characters and a name per variable.
  text.reserve(text.size() + r.result->solutions.size() * (48 + 40 * reported.size()));
  int k = 0;
  for (const SolutionBox& s : r.result->solutions) {
    AppendSolBoxLine(&text, *r.original, reported, ReportBox(*r.original, reported, *r.prepared, s), ++k);
    text.push_back('\n');
  }
  std::ostringstream tail;
  WriteStatistics(r.result->statistics, tail);
  text.append(std::move(tail).str());
  return text;
}

void WriteSolFile(const SolReport& r, std::ostream& out) { out << SolFileText(r); }

namespace {

// Cursor over the text with line/column tracking for error messages.
class SolScanner {
 public:
  SolScanner(const std::string& text, const std::string& file) : text_(text), file_(file) {}
  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek() const { return AtEnd() ? '\0' : text_[pos_]; }
  void Advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  void SkipSpace() {
    while (!AtEnd() && std::isspace(static_cast<unsigned char>(Peek()))) Advance();
  }
  double Number() {
    SkipSpace();
    const char* start = text_.c_str() + pos_;
    char* end = nullptr;
    const double v = std::strtod(start, &end);
    if (end == start) Fail("expected a number");
    for (const char* p = start; p < end; ++p) Advance();
    return v;
  }
  void Expect(char c) {
    SkipSpace();
    if (Peek() != c) Fail(std::string("expected '") + c + "'");
    Advance();
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError({file_, line_, col_}, what + " in a box group");
  }
  size_t pos() const { return pos_; }

 private:
  const std::string& text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1;
  int col_ = 1;
};

constexpr int kMaxBoxSize = 10'000'000;

SolFileBox ParseGroup(SolScanner& s, bool verified) {
  SolFileBox box;
  box.verified = verified;
  const double n = s.Number();
  if (n < 0 || n > kMaxBoxSize || n != std::floor(n)) s.Fail("bad interval count");
  for (int i = 0; i < static_cast<int>(n); ++i) {
    s.SkipSpace();
    std::string name;
    while (!s.AtEnd() && s.Peek() != '[' && s.Peek() != '}' && !std::isspace(static_cast<unsigned char>(s.Peek()))) {
      name += s.Peek();
      s.Advance();
    }
    s.Expect('[');
    const double lo = s.Number();
    s.Expect(',');
    const double hi = s.Number();
    s.Expect(']');
    box.box.push_back({lo, hi});
    box.names.push_back(name);
  }
  s.Expect('}');
  return box;
}

}  // namespace

std::vector<SolFileBox> ParseSolBoxes(const std::string& text, const std::string& file_name) {
  std::vector<SolFileBox> boxes;
  SolScanner s(text, file_name);
  size_t line_start = 0;
  while (!s.AtEnd()) {
    if (s.Peek() == '\n') line_start = s.pos() + 1;
    if (s.Peek() != '{') {
      s.Advance();
      continue;
    }
    const bool verified = text.substr(line_start, s.pos() - line_start).find("<S>") != std::string::npos;
    s.Advance();
    boxes.push_back(ParseGroup(s, verified));
  }
  return boxes;
}

std::vector<SolFileBox> ReadSolFile(const std::string& path) {
  return ParseSolBoxes(ReadTextFile(path, 1ULL << 32), path);
}

}  // namespace cuik
