#include "prepare/affine_image.h"

#include <algorithm>

namespace cuik {

AffineImage AffineImage::Identity(int var) {
  AffineImage a;
  a.terms.push_back({var, 1.0, Interval(1.0)});
  return a;
}

AffineImage AffineImage::Constant(double c, Interval enclosure) {
  AffineImage a;
  a.constant = c;
  a.constant_enclosure = enclosure;
  return a;
}

const AffineTerm* AffineImage::Find(int var) const {
  for (const AffineTerm& t : terms)
    if (t.var == var) return &t;
  return nullptr;
}

Interval AffineImage::Enclose(const Box& box) const {
  // Exact shortcuts keep identities (and x = +-y) free of the one-ulp widening of each operation.
  const auto term = [&](const AffineTerm& t) {
    if (t.enclosure == Interval(1.0)) return box[t.var];
    if (t.enclosure == Interval(-1.0)) return -box[t.var];
    return t.enclosure * box[t.var];
  };
  const bool zero = constant_enclosure == Interval(0.0);
  if (terms.empty()) return constant_enclosure;
  Interval r = zero ? term(terms[0]) : constant_enclosure + term(terms[0]);
  for (size_t k = 1; k < terms.size(); ++k) r += term(terms[k]);
  return r;
}

double AffineImage::Value(const std::vector<double>& point) const {
  double r = constant;
  for (const AffineTerm& t : terms) r += t.coefficient * point[t.var];
  return r;
}

void AffineImage::Compose(int var, const AffineImage& replacement) {
  auto it =
      std::find_if(terms.begin(), terms.end(), [&](const AffineTerm& t) { return t.var == var; });
  if (it == terms.end()) return;
  const AffineTerm scaled = *it;
  terms.erase(it);
  constant += scaled.coefficient * replacement.constant;
  constant_enclosure += scaled.enclosure * replacement.constant_enclosure;
  for (const AffineTerm& r : replacement.terms) {
    auto same = std::find_if(terms.begin(), terms.end(),
                             [&](const AffineTerm& t) { return t.var == r.var; });
    if (same == terms.end()) {
      terms.push_back({r.var, scaled.coefficient * r.coefficient, scaled.enclosure * r.enclosure});
    } else {
      same->coefficient += scaled.coefficient * r.coefficient;
      same->enclosure += scaled.enclosure * r.enclosure;
    }
  }
  // An exactly cancelled term no longer depends on its variable (its enclosure still contains 0).
  std::erase_if(terms, [](const AffineTerm& t) {
    return t.coefficient == 0.0 && t.enclosure.lo == 0.0 && t.enclosure.hi == 0.0;
  });
  std::sort(terms.begin(), terms.end(),
            [](const AffineTerm& a, const AffineTerm& b) { return a.var < b.var; });
}

}  // namespace cuik
