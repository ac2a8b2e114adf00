#include "plan/tree_format.h"

#include <fmt/format.h>

#include <cctype>
#include <sstream>

#include "diag/diagnostic.h"

namespace cuik::plan {

std::string TreeFileText(const SearchTree& tree, const std::vector<std::string>& variables) {
  std::string out = fmt::format("CUIK-TREE 1\nvariables {}", variables.size());
  for (const std::string& v : variables) out += " " + v;
  out += fmt::format("\nnodes {}\n", tree.nodes.size());
  for (const TreeNode& n : tree.nodes) {
    out += fmt::format("{} {} {} {:.17g}", n.parent, n.tree, n.chart, n.cost);
    for (int i = 0; i < n.x.size(); ++i) out += fmt::format(" {:.17g}", n.x[i]);
    out += '\n';
  }
  return out;
}

namespace {

// Splits a text into lines and whitespace-separated words, remembering their columns.
struct Word {
  std::string text;
  int column = 1;
};

std::vector<Word> Words(const std::string& line) {
  std::vector<Word> words;
  for (size_t i = 0; i < line.size();) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return words;
}

double Number(const Word& w, const SourceLocation& at) {
  try {
    size_t used = 0;
    const double v = std::stod(w.text, &used);
    if (used == w.text.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError(at, fmt::format("expected a number, found '{}'", w.text));
}

int Integer(const Word& w, const SourceLocation& at) {
  const double v = Number(w, at);
  if (v != static_cast<double>(static_cast<int>(v)))
    throw InputError(at, fmt::format("expected an integer, found '{}'", w.text));
  return static_cast<int>(v);
}

}  // namespace

TreeFile ParseTreeFile(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  auto next = [&](const char* what) {
    while (std::getline(in, line)) {
      ++line_no;
      std::vector<Word> w = Words(line);
      if (!w.empty()) return w;
    }
    throw InputError({file, line_no + 1, 1}, fmt::format("the file ends before {}", what));
  };
  auto at = [&](const Word& w) { return SourceLocation{file, line_no, w.column}; };

  std::vector<Word> w = next("the header");
  if (w.size() != 2 || w[0].text != "CUIK-TREE" || w[1].text != "1")
    throw InputError({file, line_no, 1}, "not a tree file: expected 'CUIK-TREE 1'");
  TreeFile result;
  w = next("the variables line");
  if (w[0].text != "variables" || w.size() < 2) throw InputError(at(w[0]), "expected 'variables m names...'");
  const int m = Integer(w[1], at(w[1]));
  if (m < 0 || static_cast<int>(w.size()) != m + 2)
    throw InputError(at(w[1]), fmt::format("expected {} variable names", m));
  for (int i = 0; i < m; ++i) result.variables.push_back(w[i + 2].text);
  w = next("the nodes line");
  if (w[0].text != "nodes" || w.size() != 2) throw InputError(at(w[0]), "expected 'nodes n'");
  const int n = Integer(w[1], at(w[1]));
  if (n < 0) throw InputError(at(w[1]), "the number of nodes must not be negative");
  for (int i = 0; i < n; ++i) {
    w = next("a node");
    if (static_cast<int>(w.size()) != m + 4)
      throw InputError({file, line_no, 1}, fmt::format("node {} has {} fields, expected {}", i, w.size(), m + 4));
    TreeNode node;
    node.parent = Integer(w[0], at(w[0]));
    if (node.parent < -1 || node.parent >= n || node.parent == i)
      throw InputError(at(w[0]), fmt::format("the parent of node {} must be -1 or another node", i));
    node.tree = Integer(w[1], at(w[1]));
    node.chart = Integer(w[2], at(w[2]));
    node.cost = Number(w[3], at(w[3]));
    node.x.resize(m);
    for (int j = 0; j < m; ++j) node.x[j] = Number(w[j + 4], at(w[j + 4]));
    result.tree.nodes.push_back(std::move(node));
  }
  return result;
}

}  // namespace cuik::plan
