// cuik-coordinator and cuik-worker take every option from a --config file, from CUIK_* variables
// and from flags; a flag beats the file, the file beats the environment. Checked on the real
// binaries through effects they cannot fake: where the job store and the port file appear, and
// what a worker reports about itself.
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>

#include <future>

#include "process_support.h"

namespace cuik::test {
namespace {

namespace fs = std::filesystem;
using Env = std::vector<std::pair<std::string, std::string>>;

class ServiceConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("cuik_ops_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return Path(name);
  }
  // Runs the coordinator until it wrote its port file, then stops it with SIGTERM; returns its log.
  std::string RunCoordinator(const std::vector<std::string>& args, const Env& env, const std::string& port_file) {
    std::vector<std::string> argv{kCoordinatorBin};
    argv.insert(argv.end(), args.begin(), args.end());
    Process p(argv, env, Path("coordinator.log"));
    EXPECT_NE(WaitForFile(port_file, 20), "") << p.log();
    p.Signal(SIGTERM);
    EXPECT_EQ(p.Wait(20), 0) << p.log();
    return p.log();
  }
  // Runs a worker (whose coordinator does not answer) until it logged its start-up line.
  std::string RunWorker(const std::vector<std::string>& args, const Env& env) {
    std::vector<std::string> argv{kWorkerBin};
    argv.insert(argv.end(), args.begin(), args.end());
    Process p(argv, env, Path("worker.log"));
    EXPECT_TRUE(WaitUntil([&] { return p.log().find("threads, coordinator") != std::string::npos; }, 20)) << p.log();
    p.Signal(SIGTERM);
    EXPECT_EQ(p.Wait(20), 0) << p.log();
    return p.log();
  }
  fs::path dir_;
};

TEST_F(ServiceConfigTest, CoordinatorConfigFileTakesEffect) {
  const std::string config = Write("c.conf", "# comment\nlisten = \"127.0.0.1:0\"\ndata = \"" + Path("store") +
                                                 "\"\nport-file = \"" + Path("port") + "\"\nlog-level = \"warn\"\n");
  RunCoordinator({"--config", config}, {}, Path("port"));
  EXPECT_TRUE(fs::is_directory(Path("store")));
  EXPECT_FALSE(fs::is_empty(Path("store")));
}

TEST_F(ServiceConfigTest, CoordinatorEnvironmentTakesEffect) {
  RunCoordinator({}, {{"CUIK_LISTEN", "127.0.0.1:0"}, {"CUIK_DATA", Path("envstore")}, {"CUIK_PORT_FILE", Path("p")}},
                 Path("p"));
  EXPECT_TRUE(fs::is_directory(Path("envstore")));
  EXPECT_FALSE(fs::exists(dir_ / "cuik-data"));
}

TEST_F(ServiceConfigTest, FlagBeatsConfigWhichBeatsEnvironment) {
  const std::string config =
      Write("c.conf", "listen = 127.0.0.1:0\ndata = " + Path("from_file") + "\nport-file = " + Path("port") + "\n");
  const Env env{{"CUIK_DATA", Path("from_env")}};
  RunCoordinator({"--config", config, "--data", Path("from_flag")}, env, Path("port"));
  EXPECT_TRUE(fs::exists(Path("from_flag")));
  EXPECT_FALSE(fs::exists(Path("from_file")));
  EXPECT_FALSE(fs::exists(Path("from_env")));
  fs::remove(Path("port"));
  RunCoordinator({"--config", config}, env, Path("port"));
  EXPECT_TRUE(fs::exists(Path("from_file")));
  EXPECT_FALSE(fs::exists(Path("from_env")));
}

TEST_F(ServiceConfigTest, UnknownConfigKeyAndMissingFileAreErrors) {
  const std::string config = Write("bad.conf", "listn = 127.0.0.1:0\n");
  Process bad({kCoordinatorBin, "--config", config, "--listen", "127.0.0.1:0", "--data", Path("d")}, {}, Path("bad.log"));
  EXPECT_NE(bad.Wait(20), 0);
  EXPECT_NE(bad.log().find("listn"), std::string::npos) << bad.log();
  Process missing({kWorkerBin, "--config", Path("nope.conf")}, {}, Path("missing.log"));
  EXPECT_NE(missing.Wait(20), 0);
  EXPECT_NE(missing.log().find("nope.conf"), std::string::npos) << missing.log();
}

// Every option in --help names its environment variable, and each named variable is read.
TEST_F(ServiceConfigTest, HelpNamesAVariableForEveryOption) {
  for (const std::string& bin : {kCoordinatorBin, kWorkerBin}) {
    Process p({bin, "--help"}, {}, Path("help.log"));
    ASSERT_EQ(p.Wait(20), 0);
    std::istringstream lines(p.log());
    int options = 0;
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, std::regex(R"(^\s+(-\w,)?--([\w-]+))"))) continue;
      if (m[2] == "help" || m[2] == "config") continue;
      ++options;
      EXPECT_TRUE(std::regex_search(line, std::regex(R"(\(Env:CUIK_[A-Z_]+\))"))) << bin << ": " << line;
    }
    EXPECT_GE(options, bin == kCoordinatorBin ? 15 : 10) << p.log();
    fs::remove(Path("help.log"));
  }
}

TEST_F(ServiceConfigTest, WorkerConfigEnvironmentAndFlags) {
  const std::string config =
      Write("w.conf", "coordinator = \"127.0.0.1:1\"\nthreads = 3\nid = \"from-file\"\nlog-level = \"info\"\n");
  std::string log = RunWorker({"--config", config}, {});
  EXPECT_NE(log.find("cuik-worker from-file with 3 threads, coordinator 127.0.0.1:1"), std::string::npos) << log;
  fs::remove(Path("worker.log"));
  log = RunWorker({}, {{"CUIK_COORDINATOR", "127.0.0.1:2"}, {"CUIK_WORKER_THREADS", "2"}, {"CUIK_WORKER_ID", "env"}});
  EXPECT_NE(log.find("cuik-worker env with 2 threads, coordinator 127.0.0.1:2"), std::string::npos) << log;
  fs::remove(Path("worker.log"));
  log = RunWorker({"--config", config, "-j", "5"}, {{"CUIK_WORKER_ID", "env"}});
  EXPECT_NE(log.find("cuik-worker from-file with 5 threads, coordinator 127.0.0.1:1"), std::string::npos) << log;
}

TEST_F(ServiceConfigTest, SecondCoordinatorOnTheSameStoreIsRefused) {
  Process first({kCoordinatorBin, "--listen", "127.0.0.1:0", "--data", Path("d"), "--port-file", Path("port")}, {},
                Path("first.log"));
  ASSERT_NE(WaitForFile(Path("port"), 20), "") << first.log();
  Process second({kCoordinatorBin, "--listen", "127.0.0.1:0", "--data", Path("d")}, {}, Path("second.log"));
  EXPECT_EQ(second.Wait(20), 1);
  EXPECT_NE(second.log().find("in use by another cuik-coordinator"), std::string::npos) << second.log();
  first.Signal(SIGTERM);
  EXPECT_EQ(first.Wait(20), 0) << first.log();
  fs::remove(Path("port"));
  // Once the first has exited the store is free again.
  RunCoordinator({"--listen", "127.0.0.1:0", "--data", Path("d"), "--port-file", Path("port")}, {}, Path("port"));
}

int FreePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  close(fd);
  return ntohs(addr.sin_port);
}

// grpc.health.v1.Health/Check with service "" (an empty request); the response's status field.
grpc::Status HealthCheck(const std::string& address, std::string* response_bytes) {
  grpc::GenericStub stub(grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
  grpc::ByteBuffer request, response;
  grpc::Slice empty("");
  request = grpc::ByteBuffer(&empty, 1);
  std::promise<grpc::Status> done;
  stub.UnaryCall(&ctx, "/grpc.health.v1.Health/Check", grpc::StubOptions(), &request, &response,
                 [&](grpc::Status s) { done.set_value(s); });
  const grpc::Status s = done.get_future().get();
  std::vector<grpc::Slice> slices;
  if (s.ok() && response.Dump(&slices).ok())
    for (const auto& slice : slices) response_bytes->append(reinterpret_cast<const char*>(slice.begin()), slice.size());
  return s;
}

TEST_F(ServiceConfigTest, HealthServedOnMainAndPlaintextHealthPort) {
  const std::string health = "127.0.0.1:" + std::to_string(FreePort());
  Process p({kCoordinatorBin, "--listen", "127.0.0.1:0", "--data", Path("d"), "--port-file", Path("port"),
             "--health-listen", health, "--tokens", Write("tokens", "worker w secret-w\n")},
            {}, Path("c.log"));
  const std::string port = WaitForFile(Path("port"), 20);
  ASSERT_NE(port, "") << p.log();
  const std::string serving("\x08\x01", 2);  // HealthCheckResponse{status: SERVING}
  for (const std::string& address : {health, "127.0.0.1:" + port.substr(0, port.find('\n'))}) {
    std::string bytes;
    const grpc::Status s = HealthCheck(address, &bytes);
    ASSERT_TRUE(s.ok()) << address << ": " << s.error_message();
    EXPECT_EQ(bytes, serving) << address;
  }
  // The health port serves nothing else.
  std::string bytes;
  grpc::GenericStub stub(grpc::CreateChannel(health, grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  grpc::Slice empty("");
  grpc::ByteBuffer request(&empty, 1), response;
  std::promise<grpc::Status> done;
  stub.UnaryCall(&ctx, "/cuik.v1.JobService/ListJobs", grpc::StubOptions(), &request, &response,
                 [&](grpc::Status s) { done.set_value(s); });
  EXPECT_EQ(done.get_future().get().error_code(), grpc::StatusCode::UNIMPLEMENTED);
  p.Signal(SIGTERM);
  EXPECT_EQ(p.Wait(20), 0) << p.log();
}

}  // namespace
}  // namespace cuik::test
