// libFuzzer target: SubmitJob handling (JobManager::Submit) with a fuzzed problem. The input is
// the .cuik text, optionally followed by a 0xff byte and the .param text. Every outcome must be
// an accepted job or a ServiceError (the status a client gets); an accepted job is cancelled and
// deleted so the coordinator's limits are never what stops the next input.
#include <memory>
#include <string>

#include "fuzz_support.h"
#include "server/job_manager.h"

namespace {

cuik::JobManager& Manager() {
  static auto* manager = [] {
    cuik::ManagerOptions options;  // data_dir "": in-memory store, as in embedded mode
    options.max_problem_bytes = 1 << 16;
    return new cuik::JobManager(options);
  }();
  return *manager;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text = cuik::fuzz::Text(data, size);
  const size_t split = text.find('\xff');
  cuik::v1::SubmitJobRequest req;
  req.set_kind(cuik::v1::JOB_KIND_SOLVE);
  req.mutable_problem()->set_file_name("fuzz.cuik");
  req.mutable_problem()->set_cuik_text(std::string(text.substr(0, split)));
  if (split != std::string_view::npos) {
    req.mutable_problem()->set_param_file_name("fuzz.param");
    req.mutable_problem()->set_param_text(std::string(text.substr(split + 1)));
  }
  try {
    const cuik::v1::JobInfo job = Manager().Submit(req, "fuzz");
    Manager().Cancel(job.job_id(), "fuzz", true);
    Manager().Delete(job.job_id(), "fuzz", true);
  } catch (const cuik::ServiceError&) {
  }
  return 0;
}
