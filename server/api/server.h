#pragma once
// The murk server: the store, the render pool and the three services behind
// one gRPC server, with health checking and reflection on, TLS and a bearer
// token optional. murk-server and the tests both start it through this class.

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "murk/server/api/call_guard.h"
#include "murk/server/api/conversion.h"
#include "murk/server/store/volume_store.h"

namespace murk::server {

class VolumeService;
class RenderService;
class StatsService;
class WorkerPool;

struct ServerOptions {
  std::string address = "127.0.0.1:50051";  // port 0: pick a free one (see Server::port)
  store::StoreOptions store;
  int render_threads = 0;  // threads per frame; 0: all cores
  Limits limits;
  // TLS: PEM file contents. With client_ca_pem, clients must present a
  // certificate it signed.
  std::string tls_cert_pem, tls_key_pem, tls_client_ca_pem;
  std::string token;  // non-empty: every call needs "authorization: Bearer <token>"
  bool log = true;
};

class Server {
 public:
  // Throws std::runtime_error when it cannot listen or open the store.
  explicit Server(ServerOptions options);
  ~Server();
  int port() const { return port_; }
  // Stops accepting calls, lets running ones finish for up to `grace_s`
  // seconds (then cancels them), and stops the store (running solves resume at
  // the next start).
  void shutdown(double grace_s = 10.0);
  void wait();
  const Log& log() const { return log_; }

 private:
  ServerOptions options_;
  Log log_;
  CallEnv env_;
  Counters counters_;
  std::unique_ptr<store::VolumeStore> store_;
  std::unique_ptr<WorkerPool> pool_;
  std::unique_ptr<VolumeService> volumes_;
  std::unique_ptr<RenderService> renders_;
  std::unique_ptr<StatsService> stats_;
  std::unique_ptr<grpc::Server> server_;
  int port_ = 0;
  bool stopped_ = false;
};

}  // namespace murk::server
