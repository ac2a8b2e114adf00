#include "client/singular_margin.h"

#include <fmt/format.h>

#include <stdexcept>

#include "diag/diagnostic.h"
#include "kinematics/scalar_formulation.h"
#include "proto/singular_convert.h"
#include "singular/singular_equations.h"

namespace cuik {
namespace {

// The simplified variable that original variable v became (v = *scale times it), or -1 when
// Prepare replaced it by another expression (or dropped it).
int SimplifiedVariable(const AtlasProblem& p, int v, double* scale) {
  const VariableImage& image = p.prepared.map.images()[v];
  if (image.free || image.terms.size() != 1 || image.terms[0].second == 0.0 || image.constant != 0.0) return -1;
  *scale = image.terms[0].second;
  return image.terms[0].first;
}

singular::MeasureInput Resolve(const AtlasProblem& p, const std::string& text) {
  singular::MeasureInput in;
  in.name = text;
  in.variable = p.prepared.system.FindVariable(text);
  if (in.variable >= 0) return in;
  const WorldProblem* w = p.loaded.world.get();
  const singular::CoordinateSpec spec = singular::ParseCoordinate(text);
  if (!w || spec.link.empty() || spec.component != 3)
    throw std::invalid_argument(fmt::format("input '{}': not a variable of the simplified system{}", text,
                                            w ? " (nor LINK.rz)" : ""));
  const auto& links = w->world.links;
  int l = -1;
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == spec.link) l = static_cast<int>(i);
  if (l < 0) throw std::invalid_argument("input '" + text + "': unknown link '" + spec.link + "'");
  if (l == 0) throw std::invalid_argument("input '" + text + "': the ground link does not rotate");
  const auto& axis = w->generated.scalar->links[l].frame[0];
  if (axis[0] < 0 || axis[1] < 0)
    throw std::invalid_argument("input '" + text + "': the link has no axis variables in this representation");
  in.variable = -1;
  in.cos_variable = SimplifiedVariable(p, axis[0], &in.cos_scale);
  in.sin_variable = SimplifiedVariable(p, axis[1], &in.sin_scale);
  if (in.cos_variable < 0 || in.sin_variable < 0)
    throw std::invalid_argument("input '" + text + "': the link's axis variables were simplified away");
  return in;
}

}  // namespace

void AddSingularMarginOptions(CLI::App& cmd, SingularMarginOptions& o, const std::string& purpose,
                              bool with_avoid) {
  CLI::Option* inputs = cmd.add_option("--inputs", o.inputs,
                 "Actuated coordinates for the forward-singularity measure: variables of the simplified "
                 "system (as named in NAME.atlas) or, for worlds, LINK.rz; " + purpose)
      ->delimiter(',');
  cmd.add_option("--singular-margin", o.margin,
                 fmt::format("Smallest accepted forward-singularity measure (default {:g})", kDefaultSingularMargin))
      ->check(CLI::NonNegativeNumber)
      ->needs(inputs);
  if (with_avoid)
    cmd.add_flag("--avoid-singularities", o.avoid,
                 "Accept only states whose forward-singularity measure (smallest singular value of "
                 "dF/dx over the non-input variables, independent rows) is at least --singular-margin, "
                 "checked at every DELTA step like collisions, by every planner")
        ->needs(inputs);
}

std::vector<singular::MeasureInput> ResolveMeasureInputs(const AtlasProblem& p, const std::vector<std::string>& inputs) {
  try {
    std::vector<singular::MeasureInput> resolved;
    for (const std::string& text : inputs) resolved.push_back(Resolve(p, text));
    return resolved;
  } catch (const std::invalid_argument& e) {
    throw InputError({p.loaded.cuik_path(), 0, 0}, e.what());
  }
}

std::shared_ptr<const singular::ForwardSingularityMeasure> MakeForwardMeasure(const AtlasProblem& p,
                                                                              const std::vector<std::string>& inputs) {
  const std::vector<singular::MeasureInput> resolved = ResolveMeasureInputs(p, inputs);
  try {
    return std::make_shared<const singular::ForwardSingularityMeasure>(p.prepared.system, resolved);
  } catch (const std::invalid_argument& e) {
    throw InputError({p.loaded.cuik_path(), 0, 0}, e.what());
  }
}

atlas::PointFilter WithSingularMargin(atlas::PointFilter valid,
                                      std::shared_ptr<const singular::ForwardSingularityMeasure> measure,
                                      double margin) {
  return WithMargin(std::move(valid), std::move(measure), margin);
}

atlas::NearSingularFlags NearSingularCharts(const atlas::Atlas& atlas, const singular::ForwardSingularityMeasure& measure,
                                            double margin, const std::vector<std::string>& inputs) {
  atlas::NearSingularFlags flags;
  flags.margin = margin;
  flags.inputs = inputs;
  for (int id = 0; id < atlas.size(); ++id)
    if (measure.SmallestSingularValue(atlas.chart(id).frame.centre) < margin) flags.charts.push_back(id);
  return flags;
}

}  // namespace cuik
