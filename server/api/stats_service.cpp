#include "murk/server/api/stats_service.h"

namespace murk::server {

grpc::Status StatsService::GetStats(grpc::ServerContext* context, const v1::GetStatsRequest*,
                                    v1::GetStatsResponse* response) {
  CallGuard guard(env_, context, "GetStats");
  return guard.run([&] {
    const store::StoreStats s = store_.stats();
    response->set_solves_started(s.solves_started);
    response->set_solves_completed(s.solves_completed);
    response->set_solves_failed(s.solves_failed);
    response->set_frames_rendered(counters_.frames_rendered.load());
    response->set_cache_hits(s.cache_hits);
    response->set_cache_misses(s.cache_misses);
    response->set_queue_depth(s.queue_depth);
    response->set_active_solves(s.active_solves);
    response->set_active_streams(counters_.active_streams.load());
    response->set_cache_bytes(static_cast<std::int64_t>(s.cache_bytes));
    response->set_volumes_stored(s.volumes_stored);
    response->set_uptime_s(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - counters_.started).count());
    return grpc::Status::OK;
  });
}

}  // namespace murk::server
