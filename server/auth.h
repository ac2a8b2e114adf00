// Bearer tokens that separate client rights (submit, watch, cancel their own jobs) from worker
// rights (lease, complete) and admin rights (everything). With no tokens configured the
// coordinator is open: every caller is an anonymous admin (for a laptop or a trusted network).
#pragma once

#include <grpcpp/grpcpp.h>

#include <map>
#include <string>

namespace cuik {

/// What a token allows.
enum class Role { kClient, kWorker, kAdmin };

/// Who is calling.
struct Caller {
  std::string subject;  ///< the token's subject ("" when open)
  Role role = Role::kAdmin;
};

/// The token table.
class Authenticator {
 public:
  /// Open: no tokens.
  Authenticator() = default;
  /// Reads `role subject token` lines (role: client, worker or admin; `#` comments). Throws
  /// InputError on a malformed line.
  static Authenticator FromFile(const std::string& path);
  /// Adds a token.
  void Add(const std::string& token, Role role, const std::string& subject);
  /// The caller behind the request's `authorization: Bearer T` metadata. Returns
  /// UNAUTHENTICATED or PERMISSION_DENIED in status when the token is missing, unknown or of a
  /// role that lacks `needed` (admin may do everything).
  bool Check(const grpc::ServerContext* context, Role needed, Caller* caller, grpc::Status* status) const;
  /// True when no token is configured.
  bool open() const { return tokens_.empty(); }

 private:
  std::map<std::string, Caller> tokens_;
};

}  // namespace cuik
