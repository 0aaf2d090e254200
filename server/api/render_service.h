#pragma once
// murk.v1.RenderService: frames through a solved volume. Each stream's frames
// are rendered in order on the render pool and handed to the gRPC thread
// through a short queue; a cancelled or expired call stops the rendering
// before the next frame.

#include "murk/server/api/call_guard.h"
#include "murk/server/api/conversion.h"
#include "murk/server/api/worker_pool.h"
#include "murk/server/store/volume_store.h"
#include "murk/v1/render_service.grpc.pb.h"

namespace murk::server {

class RenderService final : public v1::RenderService::Service {
 public:
  // render_threads: threads each frame uses (0: all cores).
  RenderService(store::VolumeStore& store, WorkerPool& pool, const Limits& limits, const CallEnv& env,
                Counters& counters, int render_threads)
      : store_(store), pool_(pool), limits_(limits), env_(env), counters_(counters), threads_(render_threads) {}

  grpc::Status RenderTrajectory(grpc::ServerContext* context, const v1::RenderTrajectoryRequest* request,
                                grpc::ServerWriter<v1::RenderTrajectoryResponse>* writer) override;
  grpc::Status RenderFrame(grpc::ServerContext* context, const v1::RenderFrameRequest* request,
                           v1::RenderFrameResponse* response) override;

 private:
  store::VolumeStore& store_;
  WorkerPool& pool_;
  const Limits& limits_;
  const CallEnv& env_;
  Counters& counters_;
  int threads_;
};

}  // namespace murk::server
