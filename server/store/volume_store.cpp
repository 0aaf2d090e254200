#include "murk/server/store/volume_store.h"

#include <chrono>
#include <filesystem>

#include "murk/core/scene/scene_archive.h"
#include "murk/core/solver/volume_file.h"

namespace murk::store {

namespace fs = std::filesystem;

namespace {
std::int64_t now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

template <class T>
std::size_t vector_bytes(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}
}  // namespace

std::size_t volume_bytes(const solver::SolvedVolume& v) {
  std::size_t n = sizeof v;
  for (const auto& b : v.bands) {
    const auto& m = b.medium;
    n += vector_bytes(b.source) + vector_bytes(b.seabed_direct) + vector_bytes(b.seabed_diffuse) +
         vector_bytes(b.seabed_diffuse_vehicle) + vector_bytes(b.seabed_first) +
         vector_bytes(b.seabed_first_vehicle) + vector_bytes(b.seabed_albedo) + vector_bytes(m.sigma_a) + vector_bytes(m.sigma_s) + vector_bytes(m.sigma_t) +
         vector_bytes(m.trunc_f) + vector_bytes(m.sigma_s_unscaled) + std::size_t(m.chi.size()) * sizeof(double);
  }
  return n;
}

VolumeStore::VolumeStore(StoreOptions options)
    : options_(std::move(options)),
      catalogue_((fs::create_directories(options_.data_dir + "/volumes"), options_.data_dir + "/catalogue.sqlite")) {
  recover();
  const int n = std::max(1, options_.solve_workers);
  for (int i = 0; i < n; ++i) workers_.emplace_back([this] { worker(); });
}

VolumeStore::~VolumeStore() { shutdown(); }

std::string VolumeStore::file_of(const std::string& id) const { return options_.data_dir + "/volumes/" + id + ".murkvol"; }

void VolumeStore::recover() {
  // Temporary files are writes a crash cut short; the rename never happened.
  for (const auto& e : fs::directory_iterator(options_.data_dir + "/volumes"))
    if (e.path().extension() == ".tmp") fs::remove(e.path());
  std::lock_guard lock(mutex_);
  // The interrupted rows are listed before the solved ones are checked, so
  // that the rows the check re-queues are not taken for interrupted ones (and
  // queued twice).
  const std::vector<VolumeRecord> unfinished = catalogue_.unfinished();
  verify_solved();
  for (VolumeRecord r : unfinished) {
    // A complete file means only the final row update was lost.
    try {
      const solver::SolvedVolume v = solver::read_volume(file_of(r.id));
      r.state = VolumeState::solved;
      r.report = v.report.text();
      r.file_bytes = static_cast<std::int64_t>(fs::file_size(file_of(r.id)));
      r.solve_seconds = v.report.seconds;
      update(r);
      continue;
    } catch (const std::exception&) {
    }
    try {
      requeue(r);
    } catch (const std::exception& e) {
      r.state = VolumeState::failed;
      r.error = std::string("interrupted by a restart and cannot be resumed: ") + e.what();
      update(r);
    }
  }
}

// A row that says solved must have its whole file: a file that is missing or
// fails its checksum (a disk fault, a hand edit) is marked failed with the
// reason, and solved again when the row keeps its scene.
void VolumeStore::verify_solved() {
  std::string after;
  for (;;) {
    const std::vector<VolumeRecord> page = catalogue_.list(after, 256);
    if (page.empty()) return;
    after = page.back().id;
    for (VolumeRecord r : page) {
      if (r.state != VolumeState::solved) continue;
      try {
        solver::read_volume(file_of(r.id));
        continue;
      } catch (const std::exception& e) {
        r.error = std::string("its file failed the check at start-up: ") + e.what();
      }
      std::error_code ec;
      fs::remove(file_of(r.id), ec);
      try {
        requeue(r);
      } catch (const std::exception& e) {
        r.state = VolumeState::failed;
        r.error += std::string("; it cannot be solved again: ") + e.what();
        update(r);
      }
    }
  }
}

void VolumeStore::requeue(VolumeRecord r) {
  if (r.scene.empty()) throw std::runtime_error("its row was written by an older murk; create it again");
  Job job{r.id, scene::decode_scene(r.scene), {}, nullptr};
  job.settings = solver::resolve_settings(job.scene);
  r.state = VolumeState::queued;
  r.resumed = true;
  update(r);
  enqueue(std::move(job));
}

void VolumeStore::update(const VolumeRecord& r) {
  catalogue_.put(r);
  ++live_[r.id].version;
  changed_.notify_all();
}

void VolumeStore::enqueue(Job job) {
  auto& live = live_[job.id];
  live.cancel = std::make_shared<std::atomic<bool>>(false);
  live.progress = {};
  job.cancel = live.cancel;
  queue_.push_back(std::move(job));
  work_.notify_one();
}

VolumeStore::Created VolumeStore::create(const std::string& id, const scene::SceneDesc& scene,
                                         const solver::SolverSettings& settings) {
  std::unique_lock lock(mutex_);
  if (auto r = catalogue_.get(id);
      r && r->state != VolumeState::failed && r->state != VolumeState::cancelled) {
    return {{*r, live_[id].progress, live_[id].version}, true};
  }
  if (stopping_) throw Busy("the server is shutting down");
  if (int(queue_.size()) >= options_.max_queued)
    throw Busy("the solve queue is full (" + std::to_string(queue_.size()) + " waiting)");
  VolumeRecord r;
  r.id = id;
  r.scene_name = scene.name;
  r.scene = scene::encode_scene(scene);
  r.state = VolumeState::queued;
  r.bands = scene.wavelengths.size();
  r.voxels = std::int64_t(settings.grid[0]) * settings.grid[1] * settings.grid[2];
  r.ordinates = static_cast<std::int64_t>(solver::make_quadrature(settings).size());
  r.create_time_ms = now_ms();
  update(r);
  enqueue(Job{id, scene, settings, nullptr});
  return {{r, {}, live_[id].version}, false};
}

std::optional<VolumeStatus> VolumeStore::get(const std::string& id) const {
  std::lock_guard lock(mutex_);
  auto r = catalogue_.get(id);
  if (!r) return std::nullopt;
  auto it = live_.find(id);
  return VolumeStatus{*r, it != live_.end() ? it->second.progress : solver::Progress{},
                      it != live_.end() ? it->second.version : 0};
}

std::optional<VolumeStatus> VolumeStore::wait(const std::string& id, std::uint64_t seen, int timeout_ms) const {
  {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] {
      auto it = live_.find(id);
      return stopping_ || it == live_.end() || it->second.version != seen;
    });
  }
  return get(id);
}

std::vector<VolumeRecord> VolumeStore::list(const std::string& after, int limit) const {
  return catalogue_.list(after, limit);
}

VolumeStatus VolumeStore::cancel(const std::string& id) {
  std::lock_guard lock(mutex_);
  auto r = catalogue_.get(id);
  if (!r) throw NotFound("volumes/" + id + " does not exist");
  if (r->state == VolumeState::queued) {
    for (auto it = queue_.begin(); it != queue_.end(); ++it)
      if (it->id == id) {
        queue_.erase(it);
        break;
      }
    r->state = VolumeState::cancelled;
    r->error = "cancelled before it started";
    update(*r);
  } else if (r->state == VolumeState::solving) {
    if (auto it = live_.find(id); it != live_.end() && it->second.cancel) it->second.cancel->store(true);
    changed_.notify_all();
  }
  return {*r, live_[id].progress, live_[id].version};
}

void VolumeStore::remove(const std::string& id) {
  std::unique_lock lock(mutex_);
  auto r = catalogue_.get(id);
  if (!r) throw NotFound("volumes/" + id + " does not exist");
  for (auto it = queue_.begin(); it != queue_.end(); ++it)
    if (it->id == id) {
      queue_.erase(it);
      break;
    }
  if (auto it = live_.find(id); it != live_.end() && it->second.cancel) it->second.cancel->store(true);
  catalogue_.remove(id);
  std::error_code ec;
  fs::remove(file_of(id), ec);
  if (auto it = cache_.find(id); it != cache_.end()) {
    cache_used_ -= it->second.first.bytes;
    lru_.erase(it->second.second);
    cache_.erase(it);
  }
  ++live_[id].version;
  changed_.notify_all();
}

void VolumeStore::insert_cache(const std::string& id, std::shared_ptr<const solver::SolvedVolume> v) {
  if (cache_.count(id)) return;
  const std::size_t bytes = volume_bytes(*v);
  lru_.push_front(id);
  cache_[id] = {Cached{std::move(v), bytes}, lru_.begin()};
  cache_used_ += bytes;
  // Least recently used first; the newest stays even when alone over budget
  // (its users hold it anyway).
  while (cache_used_ > options_.cache_bytes && lru_.size() > 1) {
    const std::string victim = lru_.back();
    lru_.pop_back();
    cache_used_ -= cache_[victim].first.bytes;
    cache_.erase(victim);
  }
}

std::shared_ptr<const solver::SolvedVolume> VolumeStore::load(const std::string& id) {
  {
    std::lock_guard lock(mutex_);
    auto r = catalogue_.get(id);
    if (!r) throw NotFound("volumes/" + id + " does not exist");
    if (r->state != VolumeState::solved)
      throw NotSolved("volumes/" + id + " is " + to_string(r->state) + ", not solved");
    if (auto it = cache_.find(id); it != cache_.end()) {
      ++stats_.cache_hits;
      lru_.splice(lru_.begin(), lru_, it->second.second);
      return it->second.first.volume;
    }
    ++stats_.cache_misses;
  }
  // Read outside the lock: a big file takes a while and others may proceed.
  auto v = std::make_shared<const solver::SolvedVolume>(solver::read_volume(file_of(id)));
  std::lock_guard lock(mutex_);
  insert_cache(id, v);
  return v;
}

StoreStats VolumeStore::stats() const {
  std::lock_guard lock(mutex_);
  StoreStats s = stats_;
  s.queue_depth = static_cast<int>(queue_.size());
  s.cache_bytes = cache_used_;
  s.volumes_stored = catalogue_.count();
  return s;
}

void VolumeStore::shutdown() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_ && workers_.empty()) return;
    stopping_ = true;
    for (auto& [id, live] : live_)
      if (live.cancel) live.cancel->store(true);
    work_.notify_all();
    changed_.notify_all();
  }
  for (auto& t : workers_) t.join();
  workers_.clear();
}

void VolumeStore::worker() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      work_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    try {
      run(job);
    } catch (const std::exception&) {
      // The catalogue refused a row update (a full disk: "database or disk is
      // full"). Escaping this thread would end the process. The row keeps its
      // last committed state, queued or solving, as after a kill, so the next
      // start resumes the solve or adopts its file; meanwhile the server goes
      // on serving what it has. Watchers are woken to read the row again.
      std::lock_guard lock(mutex_);
      ++live_[job.id].version;
      changed_.notify_all();
    }
  }
}

void VolumeStore::run(Job& job) {
  VolumeRecord r;
  {
    std::lock_guard lock(mutex_);
    auto row = catalogue_.get(job.id);
    if (!row) return;  // deleted while queued
    r = *row;
    r.state = VolumeState::solving;
    r.error.clear();
    update(r);
    ++stats_.solves_started;
    ++stats_.active_solves;
  }
  solver::SolveControl control;
  control.cancel = job.cancel.get();
  const bool hold = !options_.hold_scene.empty() && job.scene.name == options_.hold_scene;
  control.on_progress = [&](const solver::Progress& p) {
    std::unique_lock lock(mutex_);
    auto& live = live_[job.id];
    live.progress = p;
    ++live.version;
    changed_.notify_all();
    if (hold) changed_.wait(lock, [&] { return job.cancel->load(); });
  };
  solver::SolverSettings settings = job.settings;
  settings.threads = options_.solve_threads;
  std::shared_ptr<const solver::SolvedVolume> solved;
  std::string error;
  bool cancelled = false;
  try {
    auto v = std::make_shared<solver::SolvedVolume>(solver::solve(job.scene, settings, control));
    solver::write_volume(*v, file_of(job.id));
    r.report = v->report.text();
    r.solve_seconds = v->report.seconds;
    r.file_bytes = static_cast<std::int64_t>(fs::file_size(file_of(job.id)));
    solved = std::move(v);
  } catch (const solver::SolveCancelled&) {
    cancelled = true;
  } catch (const std::exception& e) {
    error = e.what();
  }
  std::lock_guard lock(mutex_);
  --stats_.active_solves;
  if (!catalogue_.get(job.id)) {  // deleted while solving
    std::error_code ec;
    fs::remove(file_of(job.id), ec);
    return;
  }
  if (solved) {
    r.state = VolumeState::solved;
    r.solve_time_ms = now_ms();
    ++stats_.solves_completed;
    insert_cache(job.id, solved);
  } else if (cancelled && stopping_) {
    r.state = VolumeState::queued;  // resumed at the next start
  } else if (cancelled) {
    r.state = VolumeState::cancelled;
    r.error = "cancelled while solving";
  } else {
    r.state = VolumeState::failed;
    r.error = error;
    ++stats_.solves_failed;
  }
  update(r);
}

}  // namespace murk::store
