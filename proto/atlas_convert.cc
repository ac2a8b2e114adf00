#include "proto/atlas_convert.h"

#include <cmath>

namespace cuik {
namespace {

bool AllFinite(const google::protobuf::RepeatedField<double>& values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

}  // namespace

v1::ChartFrameMsg ToProto(const atlas::ChartFrame& frame) {
  v1::ChartFrameMsg msg;
  msg.mutable_centre()->Add(frame.centre.data(), frame.centre.data() + frame.centre.size());
  msg.mutable_tangent()->Add(frame.tangent.data(), frame.tangent.data() + frame.tangent.size());
  msg.mutable_rows()->Add(frame.rows.begin(), frame.rows.end());
  return msg;
}

bool FromProto(const v1::ChartFrameMsg& msg, int m, int k, atlas::ChartFrame* frame) {
  if (msg.centre_size() != m || msg.tangent_size() != m * k || msg.rows_size() > m) return false;
  if (!AllFinite(msg.centre()) || !AllFinite(msg.tangent())) return false;
  frame->centre = Eigen::Map<const Eigen::VectorXd>(msg.centre().data(), m);
  frame->tangent = Eigen::Map<const Eigen::MatrixXd>(msg.tangent().data(), m, k);
  frame->rows.assign(msg.rows().begin(), msg.rows().end());
  for (size_t i = 0; i < frame->rows.size(); ++i)
    if (frame->rows[i] < 0 || (i > 0 && frame->rows[i] <= frame->rows[i - 1])) return false;
  return true;
}

v1::ExpansionOutcome ToProto(uint32_t index, const atlas::ExpansionResult& result) {
  v1::ExpansionOutcome msg;
  msg.set_index(index);
  switch (result.status) {
    case atlas::ExpansionStatus::kNewChart:
      msg.set_status(v1::ExpansionOutcome::STATUS_NEW_CHART);
      *msg.mutable_frame() = ToProto(result.frame);
      break;
    case atlas::ExpansionStatus::kOutOfDomain:
      msg.set_status(v1::ExpansionOutcome::STATUS_OUT_OF_DOMAIN);
      break;
    case atlas::ExpansionStatus::kFailed:
      msg.set_status(v1::ExpansionOutcome::STATUS_FAILED);
      break;
  }
  msg.mutable_t()->Add(result.t.data(), result.t.data() + result.t.size());
  msg.set_attempts(static_cast<uint32_t>(result.attempts));
  return msg;
}

bool FromProto(const v1::ExpansionOutcome& msg, int m, int k, atlas::ExpansionResult* result) {
  if (!AllFinite(msg.t()) || (msg.t_size() != 0 && msg.t_size() != k)) return false;
  result->t = Eigen::Map<const Eigen::VectorXd>(msg.t().data(), msg.t_size());
  result->attempts = static_cast<int>(msg.attempts());
  switch (msg.status()) {
    case v1::ExpansionOutcome::STATUS_NEW_CHART:
      result->status = atlas::ExpansionStatus::kNewChart;
      return FromProto(msg.frame(), m, k, &result->frame);
    case v1::ExpansionOutcome::STATUS_OUT_OF_DOMAIN:
      result->status = atlas::ExpansionStatus::kOutOfDomain;
      return true;
    case v1::ExpansionOutcome::STATUS_FAILED:
      result->status = atlas::ExpansionStatus::kFailed;
      return true;
    default:
      return false;
  }
}

}  // namespace cuik
