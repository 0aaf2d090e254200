#include "murk/server/api/server.h"

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>

#include <stdexcept>

#include "murk/server/api/render_service.h"
#include "murk/server/api/stats_service.h"
#include "murk/server/api/volume_service.h"
#include "murk/server/api/worker_pool.h"

namespace murk::server {

Server::Server(ServerOptions options) : options_(std::move(options)) {
  env_.token = options_.token;
  env_.log = options_.log ? &log_ : nullptr;
  options_.store.max_queued = options_.limits.max_queued_solves;
  options_.store.solve_workers = options_.limits.max_concurrent_solves;
  store_ = std::make_unique<store::VolumeStore>(options_.store);
  pool_ = std::make_unique<WorkerPool>(options_.limits.max_streams);
  volumes_ = std::make_unique<VolumeService>(*store_, options_.limits, env_);
  renders_ = std::make_unique<RenderService>(*store_, *pool_, options_.limits, env_, counters_, options_.render_threads);
  stats_ = std::make_unique<StatsService>(*store_, counters_, env_);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  std::shared_ptr<grpc::ServerCredentials> creds;
  if (!options_.tls_cert_pem.empty()) {
    grpc::SslServerCredentialsOptions ssl(options_.tls_client_ca_pem.empty()
                                              ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                                              : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
    ssl.pem_root_certs = options_.tls_client_ca_pem;
    ssl.pem_key_cert_pairs.push_back({options_.tls_key_pem, options_.tls_cert_pem});
    creds = grpc::SslServerCredentials(ssl);
  } else {
    creds = grpc::InsecureServerCredentials();
  }
  grpc::ServerBuilder builder;
  builder.AddListeningPort(options_.address, creds, &port_);
  builder.SetMaxReceiveMessageSize(options_.limits.max_message_bytes);
  builder.SetMaxSendMessageSize(options_.limits.max_message_bytes);
  builder.RegisterService(volumes_.get());
  builder.RegisterService(renders_.get());
  builder.RegisterService(stats_.get());
  server_ = builder.BuildAndStart();
  if (!server_ || port_ == 0) {
    store_->shutdown();
    throw std::runtime_error("cannot listen on " + options_.address);
  }
  server_->GetHealthCheckService()->SetServingStatus(true);
  if (env_.log)
    log_.write("info", "started",
               "\"address\":" + Log::quote(options_.address) + ",\"port\":" + std::to_string(port_) +
                   ",\"tls\":" + (options_.tls_cert_pem.empty() ? "false" : "true") +
                   ",\"token\":" + (options_.token.empty() ? "false" : "true") +
                   ",\"data_dir\":" + Log::quote(options_.store.data_dir));
}

Server::~Server() { shutdown(); }

void Server::shutdown(double grace_s) {
  if (stopped_) return;
  stopped_ = true;
  server_->GetHealthCheckService()->SetServingStatus(false);
  // Solves first: watchers see the store stop and end; then the calls get
  // their grace period.
  store_->shutdown();
  server_->Shutdown(std::chrono::system_clock::now() +
                    std::chrono::milliseconds(static_cast<long long>(grace_s * 1000)));
  server_->Wait();
  pool_.reset();  // render jobs have all stopped with their streams
  if (env_.log) log_.write("info", "stopped", "");
}

void Server::wait() { server_->Wait(); }

}  // namespace murk::server
