#include "proto/singular_convert.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cuik {
namespace {

void CheckIndex(int index, int m, const std::string& input) {
  if (index < 0 || index >= m)
    throw std::invalid_argument("singularity input '" + input + "': variable index " + std::to_string(index) +
                                " is not one of the " + std::to_string(m) + " prepared variables");
}

}  // namespace

v1::SingularMargin ToProto(const std::vector<singular::MeasureInput>& inputs, double margin) {
  v1::SingularMargin msg;
  msg.set_margin(margin);
  for (const singular::MeasureInput& in : inputs) {
    v1::SingularInput* out = msg.add_inputs();
    out->set_name(in.name);
    out->set_variable(in.variable);
    out->set_cos_variable(in.cos_variable);
    out->set_sin_variable(in.sin_variable);
    out->set_cos_scale(in.cos_scale);
    out->set_sin_scale(in.sin_scale);
  }
  return msg;
}

std::shared_ptr<const singular::ForwardSingularityMeasure> MeasureOf(const System& system,
                                                                     const v1::SingularMargin& msg) {
  const int m = static_cast<int>(system.variables.size());
  if (!std::isfinite(msg.margin()) || msg.margin() < 0)
    throw std::invalid_argument("the singularity margin must be a finite number >= 0");
  if (msg.inputs().empty()) throw std::invalid_argument("avoiding singularities needs at least one input");
  std::vector<singular::MeasureInput> inputs;
  for (const v1::SingularInput& in : msg.inputs()) {
    singular::MeasureInput& r = inputs.emplace_back();
    r.name = in.name();
    r.variable = in.variable();
    if (r.variable >= 0) {
      CheckIndex(r.variable, m, r.name);
      continue;
    }
    if (r.variable != -1) CheckIndex(r.variable, m, r.name);
    CheckIndex(in.cos_variable(), m, r.name);
    CheckIndex(in.sin_variable(), m, r.name);
    if (!std::isfinite(in.cos_scale()) || !std::isfinite(in.sin_scale()) || in.cos_scale() == 0 ||
        in.sin_scale() == 0)
      throw std::invalid_argument("singularity input '" + r.name + "': bad angle scales");
    r.cos_variable = in.cos_variable();
    r.sin_variable = in.sin_variable();
    r.cos_scale = in.cos_scale();
    r.sin_scale = in.sin_scale();
  }
  return std::make_shared<const singular::ForwardSingularityMeasure>(system, inputs);
}

atlas::PointFilter WithMargin(atlas::PointFilter valid, std::shared_ptr<const singular::ForwardSingularityMeasure> measure,
                              double margin) {
  return [valid = std::move(valid), measure = std::move(measure), margin](const Eigen::VectorXd& x) {
    return (!valid || valid(x)) && measure->SmallestSingularValue(x) >= margin;
  };
}

}  // namespace cuik
