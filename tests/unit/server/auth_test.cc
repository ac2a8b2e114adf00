// Authenticator: the token file format (errors carry file:line:column) and the rights of each
// role, checked through the real gRPC services on an in-process channel: a client token cannot
// lease, a worker token cannot submit, admin can do both, jobs belong to the token's subject, and
// with no tokens the coordinator is open.
#include "server/auth.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "client/problem_loader.h"
#include "diag/diagnostic.h"
#include "proto/convert.h"
#include "server/services.h"

namespace cuik {
namespace {

namespace fs = std::filesystem;

class TokenFile {
 public:
  explicit TokenFile(const std::string& text) {
    std::string pattern = (fs::temp_directory_path() / "cuik_tokens_XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    path_ = dir_ + "/tokens.txt";
    std::ofstream(path_) << text;
  }
  ~TokenFile() { fs::remove_all(dir_); }
  const std::string& path() const { return path_; }

 private:
  std::string dir_;
  std::string path_;
};

// The location and message of the InputError that reading text as a token file throws.
InputError ErrorOf(const std::string& text, std::string* path) {
  TokenFile file(text);
  *path = file.path();
  try {
    Authenticator::FromFile(file.path());
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError({}, "");
}

TEST(Authenticator, MalformedLinesGiveTheirLineNumber) {
  struct Case {
    std::string text;
    int line;
    std::string fragment;
  };
  const Case cases[] = {
      {"client alice\n", 1, "expected 'ROLE SUBJECT TOKEN'"},
      {"# tokens\n\nclient alice t1\nboss bob t2\n", 4, "unknown role 'boss'"},
      {"worker w1 t1 extra\n", 1, "expected 'ROLE SUBJECT TOKEN'"},
      {"admin root t0\n  client   # no subject\n", 2, "expected"},
  };
  for (const Case& c : cases) {
    std::string path;
    const InputError e = ErrorOf(c.text, &path);
    EXPECT_EQ(e.where().file, path);
    EXPECT_EQ(e.where().line, c.line) << c.text;
    EXPECT_NE(e.message().find(c.fragment), std::string::npos) << e.message();
    const std::string prefix = path + ":" + std::to_string(c.line) + ":";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

TEST(Authenticator, MissingFileIsAnInputError) {
  EXPECT_THROW(Authenticator::FromFile("/nonexistent/cuik/tokens.txt"), InputError);
}

TEST(Authenticator, OpenModeAdmitsEveryoneAsAdmin) {
  Authenticator open;
  EXPECT_TRUE(open.open());
  grpc::ServerContext context;
  Caller caller{"someone", Role::kClient};
  grpc::Status status;
  EXPECT_TRUE(open.Check(&context, Role::kWorker, &caller, &status));
  EXPECT_EQ(caller.role, Role::kAdmin);
  EXPECT_EQ(caller.subject, "");
  TokenFile comments_only("# nobody yet\n\n   \n");
  EXPECT_TRUE(Authenticator::FromFile(comments_only.path()).open());
}

TEST(Authenticator, NoMetadataIsUnauthenticatedWhenTokensExist) {
  Authenticator auth;
  auth.Add("t", Role::kClient, "alice");
  grpc::ServerContext context;
  Caller caller;
  grpc::Status status;
  EXPECT_FALSE(auth.Check(&context, Role::kClient, &caller, &status));
  EXPECT_EQ(status.error_code(), grpc::StatusCode::UNAUTHENTICATED);
}

// The coordinator's services on an in-process channel with a given token table.
class Coordinator {
 public:
  explicit Coordinator(Authenticator auth)
      : auth_(std::move(auth)),
        manager_(ManagerOptions{}),
        jobs_(manager_, auth_),
        work_(manager_, auth_) {
    grpc::ServerBuilder builder;
    builder.RegisterService(&jobs_);
    builder.RegisterService(&work_);
    server_ = builder.BuildAndStart();
    channel_ = server_->InProcessChannel(grpc::ChannelArguments());
    job_stub_ = v1::JobService::NewStub(channel_);
    work_stub_ = v1::WorkService::NewStub(channel_);
  }
  ~Coordinator() {
    manager_.Shutdown();
    server_->Shutdown();
  }

  grpc::Status Submit(const std::string& token, std::string* job_id = nullptr) {
    grpc::ClientContext ctx;
    Authorize(ctx, token);
    v1::SubmitJobRequest req;
    std::string base;
    *req.mutable_problem() =
        ToProto(ReadProblemTexts(
                    {std::string(CUIK_SOURCE_DIR) + "/examples/rpr3/rpr3.cuik", "", {}}, &base),
                1);
    v1::SubmitJobResponse resp;
    const grpc::Status s = job_stub_->SubmitJob(&ctx, req, &resp);
    if (job_id) *job_id = resp.job().job_id();
    if (s.ok()) {
      EXPECT_EQ(resp.job().owner(), subject_of_[token]);
    }
    return s;
  }
  grpc::Status Lease(const std::string& token) {
    grpc::ClientContext ctx;
    Authorize(ctx, token);
    v1::LeaseTasksRequest req;
    req.set_max_tasks(1);
    v1::LeaseTasksResponse resp;
    return work_stub_->LeaseTasks(&ctx, req, &resp);
  }
  grpc::Status Cancel(const std::string& token, const std::string& id) {
    grpc::ClientContext ctx;
    Authorize(ctx, token);
    v1::CancelJobRequest req;
    req.set_job_id(id);
    v1::JobInfo resp;
    return job_stub_->CancelJob(&ctx, req, &resp);
  }
  grpc::Status RawAuthorization(const std::string& value) {
    grpc::ClientContext ctx;
    ctx.AddMetadata("authorization", value);
    v1::ListJobsRequest req;
    v1::ListJobsResponse resp;
    return job_stub_->ListJobs(&ctx, req, &resp);
  }
  /// Expected owner of jobs submitted with a token.
  std::map<std::string, std::string> subject_of_;

 private:
  static void Authorize(grpc::ClientContext& ctx, const std::string& token) {
    if (!token.empty()) ctx.AddMetadata("authorization", "Bearer " + token);
  }

  Authenticator auth_;
  JobManager manager_;
  JobServiceImpl jobs_;
  WorkServiceImpl work_;
  std::unique_ptr<grpc::Server> server_;
  std::shared_ptr<grpc::Channel> channel_;
  std::unique_ptr<v1::JobService::Stub> job_stub_;
  std::unique_ptr<v1::WorkService::Stub> work_stub_;
};

TEST(Authenticator, RolesSeparateClientsFromWorkers) {
  TokenFile file(
      "# role subject token\nclient alice tok-alice\nclient bob tok-bob   # second client\n"
      "\nworker w1 tok-worker\nadmin root tok-admin\n");
  Coordinator c(Authenticator::FromFile(file.path()));
  c.subject_of_ = {{"tok-alice", "alice"}, {"tok-admin", "root"}};
  using grpc::StatusCode;

  std::string alice_job;
  EXPECT_EQ(c.Submit("tok-alice", &alice_job).error_code(), StatusCode::OK);
  EXPECT_EQ(c.Lease("tok-alice").error_code(), StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(c.Submit("tok-worker").error_code(), StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(c.Lease("tok-worker").error_code(), StatusCode::OK);
  EXPECT_EQ(c.Submit("tok-admin").error_code(), StatusCode::OK);
  EXPECT_EQ(c.Lease("tok-admin").error_code(), StatusCode::OK);

  EXPECT_EQ(c.Submit("").error_code(), StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(c.Lease("no-such-token").error_code(), StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(c.RawAuthorization("Basic tok-alice").error_code(), StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(c.RawAuthorization("Bearer tok-alice").error_code(), StatusCode::OK);

  // A job belongs to the subject that submitted it.
  EXPECT_EQ(c.Cancel("tok-bob", alice_job).error_code(), StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(c.Cancel("tok-worker", alice_job).error_code(), StatusCode::PERMISSION_DENIED);
  EXPECT_EQ(c.Cancel("tok-alice", alice_job).error_code(), StatusCode::OK);
  std::string admin_job;
  ASSERT_TRUE(c.Submit("tok-admin", &admin_job).ok());
  EXPECT_EQ(c.Cancel("tok-alice", admin_job).error_code(), StatusCode::PERMISSION_DENIED);
  std::string other;
  ASSERT_TRUE(c.Submit("tok-alice", &other).ok());
  EXPECT_EQ(c.Cancel("tok-admin", other).error_code(), StatusCode::OK);  // admin may cancel any
}

TEST(Authenticator, OpenCoordinatorServesEveryone) {
  Coordinator c{Authenticator()};
  c.subject_of_ = {{"", ""}, {"anything", ""}};
  EXPECT_TRUE(c.Submit("").ok());
  EXPECT_TRUE(c.Lease("").ok());
  EXPECT_TRUE(c.Submit("anything").ok());
}

}  // namespace
}  // namespace cuik
