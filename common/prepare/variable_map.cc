#include "prepare/variable_map.h"

namespace cuik {
namespace {

VariableImage ToVariableImage(const AffineImage& a) {
  VariableImage v;
  v.free = a.free;
  v.constant = a.constant;
  for (const AffineTerm& t : a.terms) v.terms.emplace_back(t.var, t.coefficient);
  return v;
}

Interval EncloseMonomial(const std::vector<Factor>& factors, const Box& box) {
  Interval r(1.0);
  for (const Factor& f : factors) r *= Pow(box[f.var], f.exponent);
  return r;
}

}  // namespace

VariableMap::VariableMap(std::vector<AffineImage> images, std::vector<Interval> bounds,
                         std::vector<SimplifiedSource> sources, Box ranges)
    : enclosures_(std::move(images)),
      bounds_(std::move(bounds)),
      sources_(std::move(sources)),
      ranges_(std::move(ranges)) {
  images_.reserve(enclosures_.size());
  for (const AffineImage& a : enclosures_) images_.push_back(ToVariableImage(a));
}

Box VariableMap::ToOriginal(const Box& simplified) const {
  Box out(enclosures_.size());
  for (size_t i = 0; i < enclosures_.size(); ++i) {
    const AffineImage& a = enclosures_[i];
    out[i] = a.free ? bounds_[i] : Intersect(a.Enclose(simplified), bounds_[i]);
  }
  return out;
}

std::vector<double> VariableMap::ToOriginal(const std::vector<double>& simplified) const {
  std::vector<double> out(enclosures_.size());
  for (size_t i = 0; i < enclosures_.size(); ++i) {
    const AffineImage& a = enclosures_[i];
    out[i] = a.free ? bounds_[i].Mid() : a.Value(simplified);
  }
  return out;
}

Box VariableMap::ToSimplified(const Box& original) const {
  Box out(sources_.size());
  for (size_t k = 0; k < sources_.size(); ++k)
    if (sources_[k].original >= 0) out[k] = Intersect(original[sources_[k].original], ranges_[k]);
  // An eliminated x = a + b*y also bounds y: y in (x - a) / b.
  for (size_t i = 0; i < enclosures_.size(); ++i) {
    const AffineImage& a = enclosures_[i];
    if (a.free || a.terms.size() != 1) continue;
    const AffineTerm& t = a.terms[0];
    if (sources_[t.var].original == static_cast<int>(i)) continue;  // identity
    if (t.enclosure.Mignitude() == 0.0) continue;
    out[t.var] = Intersect(out[t.var], (original[i] - a.constant_enclosure) / t.enclosure);
  }
  for (size_t k = 0; k < sources_.size(); ++k)
    if (sources_[k].original < 0)
      out[k] = Intersect(EncloseMonomial(sources_[k].monomial, out), ranges_[k]);
  return out;
}

std::vector<double> VariableMap::ToSimplified(const std::vector<double>& original) const {
  std::vector<double> out(sources_.size());
  for (size_t k = 0; k < sources_.size(); ++k)
    if (sources_[k].original >= 0) out[k] = original[sources_[k].original];
  for (size_t k = 0; k < sources_.size(); ++k) {
    if (sources_[k].original >= 0) continue;
    double v = 1.0;
    for (const Factor& f : sources_[k].monomial)
      for (int e = 0; e < f.exponent; ++e) v *= out[f.var];
    out[k] = v;
  }
  return out;
}

}  // namespace cuik
