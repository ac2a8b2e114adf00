#include "client/connection.h"

#include "io/file_text.h"

namespace cuik {

void AddServerOptions(CLI::App& command, ServerOptions& o, bool required) {
  auto* server = command.add_option("--server", o.server, "Coordinator address host:port")->envname("CUIK_SERVER");
  if (required) server->required();
  command.add_option("--token", o.token, "Bearer token")->envname("CUIK_TOKEN");
  command.add_option("--tls-ca", o.tls_ca, "CA certificate (PEM) to verify the coordinator; enables TLS")
      ->envname("CUIK_TLS_CA");
  command.add_option("--tls-cert", o.tls_cert, "Client certificate (PEM) for mutual TLS")->envname("CUIK_TLS_CERT");
  command.add_option("--tls-key", o.tls_key, "Client key (PEM) for mutual TLS")->envname("CUIK_TLS_KEY");
}

std::shared_ptr<grpc::Channel> Connect(const ServerOptions& o) {
  std::shared_ptr<grpc::ChannelCredentials> creds = grpc::InsecureChannelCredentials();
  if (!o.tls_ca.empty()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = ReadTextFile(o.tls_ca, 1 << 20);
    if (!o.tls_cert.empty()) ssl.pem_cert_chain = ReadTextFile(o.tls_cert, 1 << 20);
    if (!o.tls_key.empty()) ssl.pem_private_key = ReadTextFile(o.tls_key, 1 << 20);
    creds = grpc::SslCredentials(ssl);
  }
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(256 << 20);
  return grpc::CreateCustomChannel(o.server, creds, args);
}

}  // namespace cuik
