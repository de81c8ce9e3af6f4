// SPDX-License-Identifier: Apache-2.0
#include "core/io/temp_file.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace celfx {
namespace fs = std::filesystem;
namespace {

// The in-flight table: a slot is claimed by setting `used`, its path copied
// in, then `ready` set; the signal handler only reads slots that are ready.
// Writers of frames are few (one per frame being written), so a small table
// suffices; a temporary that finds no slot is still cleaned by its destructor
// and by remove_stale_temporaries.
constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;
struct Slot {
  std::atomic<bool> used{false};
  std::atomic<bool> ready{false};
  char path[kPathMax];
};
Slot g_slots[kSlots];

int claim_slot(const std::string& path) {
  if (path.size() + 1 > kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_slots[i].used.compare_exchange_strong(expected, true)) {
      std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
      g_slots[i].ready.store(true);
      return i;
    }
  }
  return -1;
}

void release_slot(int i) {
  if (i < 0) return;
  g_slots[i].ready.store(false);
  g_slots[i].used.store(false);
}

// True when `pid` is a live process (or one we may not signal: then it runs).
bool process_runs(long pid) {
  if (pid <= 0) return false;
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

std::string temporary_name_prefix(const std::string& final_path) {
  return "." + fs::path(final_path).filename().string() + ".celfx-tmp-";
}

TempFile::TempFile(const std::string& final_path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(final_path);
  const std::string name = temporary_name_prefix(final_path) + std::to_string(long(::getpid())) + "-" +
                           std::to_string(counter++) + p.extension().string();
  path_ = (p.parent_path() / name).string();
  slot_ = claim_slot(path_);
}

TempFile::~TempFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  release_slot(slot_);
}

Status TempFile::commit(const std::string& final_path) {
  std::error_code ec;
  fs::rename(path_, final_path, ec);
  if (ec)
    return Status::error("\"" + final_path + "\": cannot rename temporary file into place: " + ec.message());
  committed_ = true;
  release_slot(slot_);
  slot_ = -1;
  return Status::ok();
}

Status write_file_atomically(const std::string& path, const std::string& bytes) {
  TempFile tmp(path);
  {
    std::FILE* f = std::fopen(tmp.path().c_str(), "wb");
    if (!f) return Status::bad_input("cannot write '" + path + "': " + std::strerror(errno));
    const size_t n = std::fwrite(bytes.data(), 1, bytes.size(), f);
    const int err = std::ferror(f) ? errno : 0;
    if (std::fclose(f) != 0 || n != bytes.size())
      return Status::bad_input("cannot write '" + path + "': " + std::strerror(err ? err : EIO));
  }
  if (Status s = tmp.commit(path); !s) return Status::bad_input("cannot write '" + path + "': " + s.message());
  return Status::ok();
}

void remove_temporaries_in_flight() noexcept {
  for (Slot& s : g_slots)
    if (s.ready.load()) ::unlink(s.path);
}

int remove_stale_temporaries(const std::string& final_path) {
  const fs::path p(final_path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string prefix = temporary_name_prefix(final_path);
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    // The writer's pid follows the prefix: ".name.celfx-tmp-PID-N.ext".
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (process_runs(pid)) continue;
    std::error_code rm;
    if (fs::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

}  // namespace celfx
