// TLS end to end: a CA and a server certificate for 127.0.0.1/localhost are made with `openssl`
// at test time; a real TCP grpc::Server with SslServerCredentials serves a job to a worker and a
// JobClient that trust the CA. Plain-text clients and clients trusting another CA are refused.
// Skipped when openssl is not installed.
#include <grpcpp/grpcpp.h>
#include <grpcpp/security/credentials.h>
#include <grpcpp/security/server_credentials.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include "client/job_client.h"
#include "client/problem_loader.h"
#include "io/file_text.h"
#include "server/services.h"
#include "solve/local_driver.h"
#include "worker/worker.h"

namespace cuik {
namespace {

namespace fs = std::filesystem;

bool HaveOpenssl() { return std::system("command -v openssl >/dev/null 2>&1") == 0; }

// A temporary directory with ca.crt (two CAs: ca and other_ca) and server.{crt,key}.
class Certificates {
 public:
  Certificates() {
    std::string pattern = (fs::temp_directory_path() / "cuik_tls_XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    const std::string d = dir_ + "/";
    const std::string key = " -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes";
    const std::string quiet = " >>" + d + "openssl.log 2>&1";
    ok_ = Run("openssl req -x509" + key + " -keyout " + d + "ca.key -out " + d +
              "ca.crt -days 1 -subj /CN=cuik-test-ca" +
              " -addext basicConstraints=critical,CA:TRUE -addext "
              "keyUsage=critical,keyCertSign,cRLSign" +
              quiet) &&
          Run("openssl req -x509" + key + " -keyout " + d + "other.key -out " + d +
              "other.crt -days 1 -subj /CN=other-ca" +
              " -addext basicConstraints=critical,CA:TRUE -addext "
              "keyUsage=critical,keyCertSign,cRLSign" +
              quiet) &&
          Run("openssl req" + key + " -keyout " + d + "server.key -out " + d +
              "server.csr -subj /CN=localhost" + quiet);
    if (ok_) {
      const std::string ext = d + "ext.cnf";
      WriteTextFileAtomically(
          ext,
          "subjectAltName=DNS:localhost,IP:127.0.0.1\nbasicConstraints=CA:FALSE\n"
          "keyUsage=digitalSignature,keyEncipherment\nextendedKeyUsage=serverAuth\n");
      ok_ = Run("openssl x509 -req -in " + d + "server.csr -CA " + d + "ca.crt -CAkey " + d +
                "ca.key -CAcreateserial -out " + d + "server.crt -days 1 -extfile " + ext + quiet);
    }
  }
  ~Certificates() { fs::remove_all(dir_); }
  bool ok() const { return ok_; }
  std::string Read(const std::string& name) const {
    return ReadTextFile(dir_ + "/" + name, 1 << 20);
  }
  std::string log() const { return Read("openssl.log"); }

 private:
  static bool Run(const std::string& command) { return std::system(command.c_str()) == 0; }
  std::string dir_;
  bool ok_ = false;
};

std::shared_ptr<grpc::Channel> TlsChannel(const std::string& target, const std::string& ca_pem) {
  grpc::SslCredentialsOptions ssl;
  ssl.pem_root_certs = ca_pem;
  return grpc::CreateChannel(target, grpc::SslCredentials(ssl));
}

TEST(Tls, JobRunsOverTlsAndPlainTextIsRefused) {
  if (!HaveOpenssl()) GTEST_SKIP() << "openssl not installed";
  const Certificates certs;
  ASSERT_TRUE(certs.ok()) << certs.log();

  Authenticator auth;
  JobManager manager(ManagerOptions{});
  JobServiceImpl jobs(manager, auth);
  WorkServiceImpl work(manager, auth);
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({certs.Read("server.key"), certs.Read("server.crt")});
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort("127.0.0.1:0", grpc::SslServerCredentials(ssl), &port);
  builder.RegisterService(&jobs);
  builder.RegisterService(&work);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  ASSERT_NE(server, nullptr);
  ASSERT_GT(port, 0);
  const std::string target = "127.0.0.1:" + std::to_string(port);
  const std::string ca = certs.Read("ca.crt");

  WorkerOptions wo;
  wo.worker_id = "tls-worker";
  wo.threads = 1;
  wo.lease_wait_ms = 100;
  Worker worker(TlsChannel(target, ca), wo);
  std::atomic<bool> stop{false};
  std::thread worker_thread([&] { worker.Run(stop); });

  std::string base;
  const ProblemTexts texts =
      ReadProblemTexts({std::string(CUIK_SOURCE_DIR) + "/examples/rpr3/rpr3.cuik", "", {}}, &base);
  JobClient client(TlsChannel(target, ca), "");
  const v1::JobInfo job = client.Submit(texts, 1, 0);
  const WatchedJob watched = client.Watch(job.job_id(), nullptr, nullptr);
  EXPECT_EQ(watched.final_info.state(), v1::JOB_STATE_SUCCEEDED);
  const ReadyProblem ready = ReadyFromTexts(texts);
  LocalDriverOptions options;
  options.seed = 1;
  EXPECT_EQ(watched.solutions.size(),
            SolveLocally(ready.prepared.system, ready.params, options).solutions.size());
  EXPECT_GT(worker.counters().tasks.load(), 0u);

  // Plain text to a TLS port, and TLS trusting another CA, both fail.
  JobClient plain(grpc::CreateChannel(target, grpc::InsecureChannelCredentials()), "");
  EXPECT_THROW(plain.Get(job.job_id(), false), ClientError);
  JobClient stranger(TlsChannel(target, certs.Read("other.crt")), "");
  try {
    stranger.Get(job.job_id(), false);
    ADD_FAILURE() << "a server certificate from an untrusted CA was accepted";
  } catch (const ClientError& e) {
    EXPECT_EQ(e.code(), grpc::StatusCode::UNAVAILABLE) << e.what();
  }

  stop = true;
  manager.Shutdown();
  worker_thread.join();
  server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(2));
}

}  // namespace
}  // namespace cuik
