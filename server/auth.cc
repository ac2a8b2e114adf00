#include "server/auth.h"

#include <sstream>

#include "diag/diagnostic.h"
#include "io/file_text.h"

namespace cuik {

Authenticator Authenticator::FromFile(const std::string& path) {
  Authenticator a;
  std::istringstream in(ReadTextFile(path, 1 << 20));
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string role, subject, token, extra;
    if (!(words >> role)) continue;
    if (!(words >> subject >> token) || (words >> extra))
      throw InputError({path, n, 1}, "expected 'ROLE SUBJECT TOKEN'");
    Role r;
    if (role == "client") r = Role::kClient;
    else if (role == "worker") r = Role::kWorker;
    else if (role == "admin") r = Role::kAdmin;
    else throw InputError({path, n, 1}, "unknown role '" + role + "' (client, worker or admin)");
    a.Add(token, r, subject);
  }
  return a;
}

void Authenticator::Add(const std::string& token, Role role, const std::string& subject) {
  tokens_[token] = Caller{subject, role};
}

bool Authenticator::Check(const grpc::ServerContext* context, Role needed, Caller* caller,
                          grpc::Status* status) const {
  if (open()) {
    *caller = Caller{"", Role::kAdmin};
    return true;
  }
  const auto& md = context->client_metadata();
  auto it = md.find("authorization");
  if (it == md.end()) {
    *status = grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "missing 'authorization: Bearer TOKEN'");
    return false;
  }
  std::string value(it->second.data(), it->second.size());
  const std::string prefix = "Bearer ";
  if (value.rfind(prefix, 0) != 0) {
    *status = grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "authorization must be 'Bearer TOKEN'");
    return false;
  }
  auto t = tokens_.find(value.substr(prefix.size()));
  if (t == tokens_.end()) {
    *status = grpc::Status(grpc::StatusCode::UNAUTHENTICATED, "unknown token");
    return false;
  }
  if (t->second.role != needed && t->second.role != Role::kAdmin) {
    *status = grpc::Status(grpc::StatusCode::PERMISSION_DENIED,
                           needed == Role::kWorker ? "a worker token is needed" : "a client token is needed");
    return false;
  }
  *caller = t->second;
  return true;
}

}  // namespace cuik
