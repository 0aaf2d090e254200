#pragma once
// murk.v1.StatsService: what the server has done since it started.

#include "murk/server/api/call_guard.h"
#include "murk/server/store/volume_store.h"
#include "murk/v1/stats_service.grpc.pb.h"

namespace murk::server {

class StatsService final : public v1::StatsService::Service {
 public:
  StatsService(const store::VolumeStore& store, const Counters& counters, const CallEnv& env)
      : store_(store), counters_(counters), env_(env) {}

  grpc::Status GetStats(grpc::ServerContext* context, const v1::GetStatsRequest* request,
                        v1::GetStatsResponse* response) override;

 private:
  const store::VolumeStore& store_;
  const Counters& counters_;
  const CallEnv& env_;
};

}  // namespace murk::server
