#include "murk/server/store/catalogue.h"

#include <sqlite3.h>

#include <stdexcept>

namespace murk::store {

const char* to_string(VolumeState s) {
  switch (s) {
    case VolumeState::queued: return "queued";
    case VolumeState::solving: return "solving";
    case VolumeState::solved: return "solved";
    case VolumeState::failed: return "failed";
    case VolumeState::cancelled: return "cancelled";
  }
  return "unknown";
}

namespace {

constexpr const char* kColumns =
    "id, scene_name, scene, state, error, report, voxels, ordinates, file_bytes, bands, solve_seconds, "
    "create_time_ms, solve_time_ms, resumed";

// A prepared statement, finalised on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("catalogue: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  void bind(int i, const std::string& v) { sqlite3_bind_text(stmt_, i, v.data(), int(v.size()), SQLITE_TRANSIENT); }
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
  void bind(int i, double v) { sqlite3_bind_double(stmt_, i, v); }
  void bind_blob(int i, const std::string& v) {
    sqlite3_bind_blob(stmt_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
  }
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    if (rc == SQLITE_FULL) throw StorageFull(std::string("catalogue: ") + sqlite3_errmsg(db_));
    throw std::runtime_error(std::string("catalogue: ") + sqlite3_errmsg(db_));
  }
  std::string text(int i) const {
    const auto* p = sqlite3_column_text(stmt_, i);
    return p ? std::string(reinterpret_cast<const char*>(p), std::size_t(sqlite3_column_bytes(stmt_, i))) : "";
  }
  std::string blob(int i) const {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt_, i));
    return p ? std::string(p, std::size_t(sqlite3_column_bytes(stmt_, i))) : "";
  }
  std::int64_t integer(int i) const { return sqlite3_column_int64(stmt_, i); }
  double real(int i) const { return sqlite3_column_double(stmt_, i); }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

void exec(sqlite3* db, const char* sql) {
  char* err = nullptr;
  if (const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &err); rc != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    if (rc == SQLITE_FULL) throw StorageFull("catalogue: " + msg);
    throw std::runtime_error("catalogue: " + msg);
  }
}

VolumeRecord read(const Statement& s) {
  VolumeRecord r;
  r.id = s.text(0);
  r.scene_name = s.text(1);
  r.scene = s.blob(2);
  const auto state = s.integer(3);
  r.state = state >= 1 && state <= 5 ? static_cast<VolumeState>(state) : VolumeState::failed;
  r.error = s.text(4);
  r.report = s.text(5);
  r.voxels = s.integer(6);
  r.ordinates = s.integer(7);
  r.file_bytes = s.integer(8);
  r.bands = static_cast<int>(s.integer(9));
  r.solve_seconds = s.real(10);
  r.create_time_ms = s.integer(11);
  r.solve_time_ms = s.integer(12);
  r.resumed = s.integer(13) != 0;
  return r;
}

}  // namespace

Catalogue::Catalogue(const std::string& path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error(path + ": " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL;");
  exec(db_,
       "CREATE TABLE IF NOT EXISTS volumes (id TEXT PRIMARY KEY, scene_name TEXT, scene BLOB, state INTEGER, "
       "error TEXT, report TEXT, voxels INTEGER, ordinates INTEGER, file_bytes INTEGER, bands INTEGER, "
       "solve_seconds REAL, create_time_ms INTEGER, solve_time_ms INTEGER, resumed INTEGER)");
  // A store from before the scene archive keeps its YAML column and gains this
  // one, empty in its old rows (VolumeStore says what that means for them).
  bool has_scene = false;
  {
    Statement info(db_, "PRAGMA table_info(volumes)");
    while (info.step()) has_scene = has_scene || info.text(1) == "scene";
  }
  if (!has_scene) exec(db_, "ALTER TABLE volumes ADD COLUMN scene BLOB");
}

Catalogue::~Catalogue() { sqlite3_close(db_); }

void Catalogue::put(const VolumeRecord& r) {
  std::lock_guard lock(mutex_);
  Statement s(db_, std::string("INSERT OR REPLACE INTO volumes (") + kColumns +
                       ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)");
  s.bind(1, r.id);
  s.bind(2, r.scene_name);
  s.bind_blob(3, r.scene);
  s.bind(4, std::int64_t(r.state));
  s.bind(5, r.error);
  s.bind(6, r.report);
  s.bind(7, r.voxels);
  s.bind(8, r.ordinates);
  s.bind(9, r.file_bytes);
  s.bind(10, std::int64_t(r.bands));
  s.bind(11, r.solve_seconds);
  s.bind(12, r.create_time_ms);
  s.bind(13, r.solve_time_ms);
  s.bind(14, std::int64_t(r.resumed));
  s.step();
}

std::optional<VolumeRecord> Catalogue::get(const std::string& id) const {
  std::lock_guard lock(mutex_);
  Statement s(db_, std::string("SELECT ") + kColumns + " FROM volumes WHERE id = ?1");
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read(s);
}

std::vector<VolumeRecord> Catalogue::list(const std::string& after, int limit) const {
  std::lock_guard lock(mutex_);
  Statement s(db_, std::string("SELECT ") + kColumns + " FROM volumes WHERE id > ?1 ORDER BY id LIMIT ?2");
  s.bind(1, after);
  s.bind(2, std::int64_t(limit));
  std::vector<VolumeRecord> out;
  while (s.step()) out.push_back(read(s));
  return out;
}

std::vector<VolumeRecord> Catalogue::unfinished() const {
  std::lock_guard lock(mutex_);
  Statement s(db_, std::string("SELECT ") + kColumns + " FROM volumes WHERE state IN (1, 2) ORDER BY create_time_ms");
  std::vector<VolumeRecord> out;
  while (s.step()) out.push_back(read(s));
  return out;
}

bool Catalogue::remove(const std::string& id) {
  std::lock_guard lock(mutex_);
  Statement s(db_, "DELETE FROM volumes WHERE id = ?1");
  s.bind(1, id);
  s.step();
  return sqlite3_changes(db_) > 0;
}

std::int64_t Catalogue::count() const {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT COUNT(*) FROM volumes");
  s.step();
  return s.integer(0);
}

}  // namespace murk::store
