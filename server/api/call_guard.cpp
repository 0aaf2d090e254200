#include "murk/server/api/call_guard.h"

#include <absl/status/status.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "murk/core/scene/diagnostics.h"
#include "murk/server/api/conversion.h"
#include "murk/server/store/volume_store.h"

namespace murk::server {

namespace {
std::atomic<std::uint64_t> g_next_id{1};

// Only printable ASCII, at most 64 characters: the id goes into logs.
std::string clean_id(const grpc::string_ref& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && s.size() < 64; ++i) {
    const char c = v.data()[i];
    if (c > 32 && c < 127 && c != '"' && c != '\\') s += c;
  }
  return s;
}
}  // namespace

std::string Log::quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 32) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void Log::write(const std::string& level, const std::string& event, const std::string& fields) const {
  const auto now = std::chrono::system_clock::now();
  const double ts = std::chrono::duration<double>(now.time_since_epoch()).count();
  char head[96];
  std::snprintf(head, sizeof head, "{\"ts\":%.3f,\"level\":", ts);
  std::string line = head + quote(level) + ",\"event\":" + quote(event) + (fields.empty() ? "" : "," + fields) + "}\n";
  std::lock_guard lock(mutex_);
  std::cerr << line << std::flush;
}

CallGuard::CallGuard(const CallEnv& env, grpc::ServerContext* context, const char* method)
    : env_(env), context_(context), method_(method) {
  const auto& md = context->client_metadata();
  if (auto it = md.find("x-request-id"); it != md.end()) id_ = clean_id(it->second);
  if (id_.empty()) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "r%08llx", static_cast<unsigned long long>(g_next_id++));
    id_ = buf;
  }
  context->AddInitialMetadata("x-request-id", id_);
}

grpc::Status CallGuard::run(const std::function<grpc::Status()>& body, const std::function<std::string()>& detail) {
  grpc::Status status;
  if (!env_.token.empty()) {
    const auto& md = context_->client_metadata();
    auto it = md.find("authorization");
    const std::string want = "Bearer " + env_.token;
    if (it == md.end() || std::string(it->second.data(), it->second.size()) != want)
      status = grpc::Status(grpc::UNAUTHENTICATED, "a valid bearer token is required (authorization: Bearer ...)");
  }
  if (status.ok()) {
    using Kind = RequestError::Kind;
    try {
      status = body();
    } catch (const RequestError& e) {
      const auto code = e.kind() == Kind::not_found             ? grpc::NOT_FOUND
                        : e.kind() == Kind::failed_precondition ? grpc::FAILED_PRECONDITION
                        : e.kind() == Kind::resource_exhausted  ? grpc::RESOURCE_EXHAUSTED
                                                                : grpc::INVALID_ARGUMENT;
      status = grpc::Status(code, e.what());
    } catch (const scene::SceneError& e) {
      status = grpc::Status(grpc::INVALID_ARGUMENT, e.report());
    } catch (const store::NotFound& e) {
      status = grpc::Status(grpc::NOT_FOUND, e.what());
    } catch (const store::NotSolved& e) {
      status = grpc::Status(grpc::FAILED_PRECONDITION, e.what());
    } catch (const store::Busy& e) {
      status = grpc::Status(grpc::RESOURCE_EXHAUSTED, e.what());
    } catch (const store::StorageFull& e) {
      status = grpc::Status(grpc::RESOURCE_EXHAUSTED, e.what());
    } catch (const std::invalid_argument& e) {
      status = grpc::Status(grpc::INVALID_ARGUMENT, e.what());
    } catch (const std::exception& e) {
      status = grpc::Status(grpc::INTERNAL, e.what());
    }
  }
  if (env_.log) {
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    char buf[64];
    std::snprintf(buf, sizeof buf, ",\"ms\":%.1f", ms);
    // gRPC's status codes are the canonical codes, which Abseil names.
    const std::string code = absl::StatusCodeToString(static_cast<absl::StatusCode>(status.error_code()));
    std::string fields = "\"request_id\":" + Log::quote(id_) + ",\"method\":" + Log::quote(method_) +
                         ",\"code\":" + Log::quote(code) + buf;
    if (!status.ok()) fields += ",\"error\":" + Log::quote(status.error_message());
    if (detail) {
      const std::string d = detail();
      if (!d.empty()) fields += "," + d;
    }
    env_.log->write(status.ok() ? "info" : "warn", "rpc", fields);
  }
  return status;
}

}  // namespace murk::server
