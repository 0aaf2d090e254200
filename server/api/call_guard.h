#pragma once
// What every RPC does around its work: a request id (the caller's
// x-request-id, or a new one, echoed in the initial metadata), the bearer-token
// check, the mapping of exceptions to status codes, and one structured log line
// (JSON) with the method, code and duration.

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <string>

namespace murk::server {

// One JSON object per line on stderr, serialised.
class Log {
 public:
  void write(const std::string& level, const std::string& event, const std::string& fields_json) const;
  static std::string quote(const std::string& s);

 private:
  mutable std::mutex mutex_;
};

// Counters the stats RPC reports.
struct Counters {
  std::atomic<std::int64_t> frames_rendered{0};
  std::atomic<int> active_streams{0};
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
};

struct CallEnv {
  std::string token;  // empty: no token required
  const Log* log = nullptr;
};

class CallGuard {
 public:
  CallGuard(const CallEnv& env, grpc::ServerContext* context, const char* method);
  const std::string& request_id() const { return id_; }
  // Runs body unless the token is wrong; maps what it throws to a status and
  // logs the outcome. `detail` adds fields to the log line (JSON members).
  grpc::Status run(const std::function<grpc::Status()>& body, const std::function<std::string()>& detail = {});

 private:
  const CallEnv& env_;
  grpc::ServerContext* context_;
  const char* method_;
  std::string id_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace murk::server
