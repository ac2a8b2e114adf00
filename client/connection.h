// Where a command sends its jobs: a remote coordinator (--server or CUIK_SERVER), with optional
// TLS and a bearer token.
#pragma once

#include <grpcpp/grpcpp.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

namespace cuik {

/// Connection settings of a command.
struct ServerOptions {
  std::string server;   ///< host:port ("" = embedded where allowed)
  std::string token;    ///< bearer token
  std::string tls_ca;   ///< PEM file of the CA that signed the coordinator's certificate (enables TLS)
  std::string tls_cert; ///< client certificate (mutual TLS)
  std::string tls_key;  ///< client key (mutual TLS)
};

/// Adds --server, --token, --tls-ca, --tls-cert, --tls-key (each also from CUIK_SERVER,
/// CUIK_TOKEN, CUIK_TLS_CA, CUIK_TLS_CERT, CUIK_TLS_KEY).
void AddServerOptions(CLI::App& command, ServerOptions& options, bool required);
/// A channel to options.server; throws InputError when a TLS file cannot be read.
std::shared_ptr<grpc::Channel> Connect(const ServerOptions& options);

}  // namespace cuik
