#pragma once
// The volume catalogue: one SQLite row per volume (its content id, scene,
// state, report and timings), in WAL mode with full synchronous commits, so a
// crash never loses a committed state. The solved data itself lives in
// checksummed volume files beside it (solver/volume_file.h).

#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;

namespace murk::store {

// The disk under the store is full: the catalogue could not write (SQLite's
// SQLITE_FULL). The API answers RESOURCE_EXHAUSTED; what was committed stays.
class StorageFull : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class VolumeState { queued = 1, solving = 2, solved = 3, failed = 4, cancelled = 5 };
const char* to_string(VolumeState s);

struct VolumeRecord {
  std::string id;          // 16 hex digits: the content id of `scene`
  std::string scene_name;
  std::string scene;       // the typed scene (scene_archive.h); empty in rows of an older murk
  VolumeState state = VolumeState::queued;
  std::string error;       // failed / cancelled: why
  std::string report;      // solved: the solver's report
  std::int64_t voxels = 0, ordinates = 0, file_bytes = 0;
  int bands = 0;
  double solve_seconds = 0.0;
  std::int64_t create_time_ms = 0, solve_time_ms = 0;  // Unix epoch
  bool resumed = false;
};

class Catalogue {
 public:
  // Opens (creating if needed) the database; throws std::runtime_error.
  explicit Catalogue(const std::string& path);
  ~Catalogue();
  Catalogue(const Catalogue&) = delete;
  Catalogue& operator=(const Catalogue&) = delete;

  void put(const VolumeRecord& r);  // insert or replace
  std::optional<VolumeRecord> get(const std::string& id) const;
  // Up to `limit` records with ids after `after`, in id order.
  std::vector<VolumeRecord> list(const std::string& after, int limit) const;
  std::vector<VolumeRecord> unfinished() const;  // queued or solving
  bool remove(const std::string& id);
  std::int64_t count() const;

 private:
  sqlite3* db_ = nullptr;
  mutable std::mutex mutex_;
};

}  // namespace murk::store
