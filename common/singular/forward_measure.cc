#include "singular/forward_measure.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "singular/add_jacobian.h"
#include "singular/regular_rows.h"

namespace cuik::singular {
namespace {

constexpr int kSamples = 6;  // as singular_problem.cc: the rows are chosen the same way

// cos(a) - scale * x = 0 or sin(a) - scale * x = 0, a COORD row like AddCoordinate's for LINK.rz.
Equation AngleRow(int angle, int value, double scale, FactorKind kind) {
  Equation e;
  e.role = EquationRole::kCoord;
  e.terms = {Monomial{1.0, {Factor{angle, kind, 1}}}, Monomial{-scale, {Factor{value}}}};
  e.Normalize();
  return e;
}

}  // namespace

ForwardSingularityMeasure::ForwardSingularityMeasure(const System& system, const std::vector<MeasureInput>& inputs,
                                                     uint64_t seed)
    : base_variables_(static_cast<int>(system.variables.size())), extended_(system) {
  if (inputs.empty()) throw std::invalid_argument("the singularity measure needs at least one input");
  std::vector<int> input_ids;
  for (const MeasureInput& in : inputs) {
    int id = in.variable;
    for (const MeasureInput& a : angles_)
      if (id < 0 && a.cos_variable == in.cos_variable && a.sin_variable == in.sin_variable)
        throw std::invalid_argument("input '" + in.name + "' is given twice");
    if (id < 0) {
      if (in.cos_variable < 0 || in.sin_variable < 0 || in.cos_variable >= base_variables_ ||
          in.sin_variable >= base_variables_)
        throw std::invalid_argument("input '" + in.name + "': no variables for its cosine and sine");
      Variable a;
      a.name = in.name + "_angle";
      a.range = Interval(-M_PI, M_PI);
      a.circular = true;
      extended_.variables.push_back(a);
      id = static_cast<int>(extended_.variables.size()) - 1;
      extended_.equations.push_back(AngleRow(id, in.cos_variable, in.cos_scale, FactorKind::kCos));
      extended_.equations.push_back(AngleRow(id, in.sin_variable, in.sin_scale, FactorKind::kSin));
      angles_.push_back(in);
      angle_ids_.push_back(id);
    } else if (id >= base_variables_) {
      throw std::invalid_argument("input '" + in.name + "' is not a variable of the system");
    }
    if (std::find(input_ids.begin(), input_ids.end(), id) != input_ids.end())
      throw std::invalid_argument("input '" + in.name + "' is given twice");
    input_ids.push_back(id);
  }
  const auto samples = SampleSolutions(extended_, kSamples, seed);
  if (samples.empty())
    throw std::invalid_argument("no point of the solution set found by Newton: the independent "
                                "equations of the singularity measure cannot be chosen");
  rows_ = IndependentRows(extended_, DifferentiableRows(extended_), samples);
  for (int v = 0; v < static_cast<int>(extended_.variables.size()); ++v)
    if (std::find(input_ids.begin(), input_ids.end(), v) == input_ids.end()) columns_.push_back(v);
  if (rows_.size() != columns_.size())
    throw std::invalid_argument("the inputs leave " + std::to_string(rows_.size()) + " independent equations in " +
                                std::to_string(columns_.size()) + " other variables: give as many inputs as the " +
                                "mechanism has degrees of freedom, each varying independently");
  jacobian_ = std::make_unique<Jacobian>(extended_, rows_);
}

std::vector<double> ForwardSingularityMeasure::Extend(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  std::vector<double> point(x.data(), x.data() + x.size());
  point.resize(extended_.variables.size(), 0.0);
  for (size_t a = 0; a < angles_.size(); ++a)
    point[angle_ids_[a]] = std::atan2(angles_[a].sin_scale * x(angles_[a].sin_variable),
                                         angles_[a].cos_scale * x(angles_[a].cos_variable));
  return point;
}

double ForwardSingularityMeasure::SmallestSingularValue(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != base_variables_) throw std::invalid_argument("point of the wrong size for the singularity measure");
  const std::vector<double> point = Extend(x);
  Eigen::MatrixXd block(rows_.size(), columns_.size());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jacobian_->EvaluateAt(point, full_);
    for (size_t c = 0; c < columns_.size(); ++c) block.col(static_cast<Eigen::Index>(c)) = full_.col(columns_[c]);
  }
  if (block.size() == 0) return 0.0;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(block).singularValues().minCoeff();
}

}  // namespace cuik::singular
