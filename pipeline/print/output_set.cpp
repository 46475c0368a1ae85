// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/print/output_set.h"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <csignal>

#include <fmt/format.h>

#include "common/files/read_file.h"
#include "common/files/unique_fd.h"
#include "common/parallel/parallel_for.h"

namespace ae::print {

namespace fs = std::filesystem;

namespace {

// Process-wide, so two sets (or two threads) staging the same name never share a temp path.
std::atomic<unsigned long> g_counter{0};

std::string errno_text(int err) { return std::error_code(err, std::generic_category()).message(); }

// ".<name>.<kind>-<pid>-<n>" beside the final file; the leading dot hides it from plain ls.
fs::path side_path(const fs::path& final_file, const char* kind) {
  const unsigned long n = g_counter.fetch_add(1);
  return final_file.parent_path() /
         fmt::format(".{}.{}-{}-{}", final_file.filename().string(), kind, static_cast<long>(::getpid()), n);
}

bool is_plain_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

Status fsync_file(const fs::path& file) {
  files::UniqueFd fd{::open(file.c_str(), O_RDONLY | O_CLOEXEC)};
  if (fd.get() < 0) return fail(fmt::format("failed to open {}: {}", file.string(), errno_text(errno)));
  if (::fsync(fd.get()) != 0) return fail(fmt::format("failed to fsync {}: {}", file.string(), errno_text(errno)));
  return ok();
}

// Makes the renames durable. Some file systems refuse fsync on a directory (EINVAL); that is not
// an error for our purpose.
Status fsync_dir(const fs::path& dir) {
  const fs::path d = dir.empty() ? fs::path(".") : dir;
  files::UniqueFd fd{::open(d.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (fd.get() < 0) return fail(fmt::format("failed to open folder {}: {}", d.string(), errno_text(errno)));
  if (::fsync(fd.get()) != 0 && errno != EINVAL)
    return fail(fmt::format("failed to fsync folder {}: {}", d.string(), errno_text(errno)));
  return ok();
}

void remove_quietly(const fs::path& file) {
  std::error_code ec;
  fs::remove(file, ec);
}

// Creates `file` (never through an existing file or link) and writes all of `bytes`. With
// `durable`, fsyncs it; without, only starts its write-back, so a later fsync finds the data on
// its way. A partly written file is removed.
Status write_new_file(const fs::path& file, std::string_view bytes, bool durable) {
  files::UniqueFd fd{::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666)};
  if (fd.get() < 0) return fail(fmt::format("failed to create {}: {}", file.string(), errno_text(errno)));
  Status st = [&]() -> Status {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd.get(), bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return fail(fmt::format("failed to write {}: {}", file.string(), errno_text(errno)));
      done += static_cast<std::size_t>(n);
    }
    if (durable && ::fsync(fd.get()) != 0)
      return fail(fmt::format("failed to fsync {}: {}", file.string(), errno_text(errno)));
#ifdef SYNC_FILE_RANGE_WRITE
    if (!durable) (void)::sync_file_range(fd.get(), 0, 0, SYNC_FILE_RANGE_WRITE);  // a hint: failure changes nothing
#endif
    if (fd.close_checked() != 0) return fail(fmt::format("failed to close {}: {}", file.string(), errno_text(errno)));
    return ok();
  }();
  if (!st.ok()) remove_quietly(file);
  return st;
}

// ".<name>.tmp-<pid>-<n>" or ".<name>.bak-<pid>-<n>" -> pid, else 0.
long side_file_pid(const std::string& file_name) {
  if (file_name.size() < 2 || file_name[0] != '.') return 0;
  std::size_t at = file_name.rfind(".tmp-");
  if (at == std::string::npos) at = file_name.rfind(".bak-");
  if (at == std::string::npos || at == 0) return 0;
  const char* p = file_name.data() + at + 5;
  const char* end = file_name.data() + file_name.size();
  long pid = 0;
  auto [after_pid, ec1] = std::from_chars(p, end, pid);
  if (ec1 != std::errc() || after_pid == p || after_pid == end || *after_pid != '-') return 0;
  unsigned long n = 0;
  auto [after_n, ec2] = std::from_chars(after_pid + 1, end, n);
  if (ec2 != std::errc() || after_n == after_pid + 1 || after_n != end) return 0;
  return pid;
}

void remove_stale_side_files(const fs::path& dir) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const long pid = side_file_pid(entry.path().filename().string());
    if (pid <= 0 || pid == static_cast<long>(::getpid())) continue;
    // Only files of processes that are gone: a live run may be writing its own.
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    remove_quietly(entry.path());
  }
}

// The names in a folder's manifest (none when it is missing or unreadable).
std::vector<std::string> read_manifest(const fs::path& dir) {
  std::vector<std::string> names;
  const fs::path file = dir / kOutputManifest;
  struct stat info {};
  if (::lstat(file.c_str(), &info) != 0 || !S_ISREG(info.st_mode) || info.st_size > (1 << 20)) return names;
  auto text = files::read_file(file, 1 << 20);
  if (!text) return names;
  std::istringstream in(*text);
  for (std::string line; std::getline(in, line);)
    if (is_plain_name(line) && line != kOutputManifest) names.push_back(line);
  return names;
}

}  // namespace

std::vector<std::string> OutputSet::names() const {
  std::vector<std::string> out;
  for (const Staged& s : staged_) out.push_back(s.name);
  return out;
}

Result<OutputSet> OutputSet::open(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail(fmt::format("failed to create output folder {}: {}", dir.string(), ec.message()));
  if (!fs::is_directory(dir, ec))
    return fail(fmt::format("failed to open output folder {}: not a folder", dir.string()));
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    return fail(fmt::format("failed to open output folder {}: {}", dir.string(), errno_text(errno)));
  remove_stale_side_files(dir);
  return OutputSet{dir};
}

OutputSet::OutputSet(OutputSet&& other) noexcept
    : dir_{std::move(other.dir_)}, staged_{std::exchange(other.staged_, {})} {}

OutputSet& OutputSet::operator=(OutputSet&& other) noexcept {
  if (this != &other) {
    discard();
    dir_ = std::move(other.dir_);
    staged_ = std::exchange(other.staged_, {});
  }
  return *this;
}

OutputSet::~OutputSet() { discard(); }

void OutputSet::discard() noexcept {
  for (const Staged& s : staged_) remove_quietly(s.temp);
  staged_.clear();
}

fs::path OutputSet::stage(const std::string& name) {
  for (const Staged& s : staged_) {
    if (s.name == name) return s.temp;
  }
  // A name with a slash would put the temp file elsewhere; flatten it here, reject it in commit().
  std::string flat = name;
  for (char& c : flat) {
    if (c == '/' || c == '\0') c = '_';
  }
  staged_.push_back({name, side_path(dir_ / (flat.empty() ? "_" : flat), "tmp")});
  return staged_.back().temp;
}

Status OutputSet::commit() {
  // 1. Check everything before touching a final name.
  for (const Staged& s : staged_) {
    std::string why;
    std::error_code ec;
    if (!is_plain_name(s.name))
      why = "not a plain file name";
    else if (!fs::is_regular_file(s.temp, ec))
      why = "the staged file " + s.temp.string() + " was never written";
    if (!why.empty()) {
      Error error = fail(fmt::format("failed to commit \"{}\" in {}: {}", s.name, dir_.string(), why));
      discard();
      return error;
    }
  }

  // 2. The new manifest is staged like the files, and everything is flushed together: fsyncs
  //    running side by side share the file system's journal commits, one after another each
  //    waits for its own (about 8 ms apiece here).
  std::string manifest;
  for (const Staged& s : staged_) manifest += s.name + "\n";
  const fs::path manifest_temp = side_path(dir_ / kOutputManifest, "tmp");
  if (Status st = write_staged_file(manifest_temp, manifest); !st.ok()) {
    discard();
    return st.error().context("failed to commit the outputs in " + dir_.string());
  }
  Status synced = parallel::parallel_for_status(staged_.size() + 1, [&](std::size_t i) -> Status {
    if (i == staged_.size())
      return fsync_file(manifest_temp).context("failed to commit the outputs in " + dir_.string());
    const Staged& s = staged_[i];
    return fsync_file(s.temp).context(fmt::format("failed to commit \"{}\" in {}", s.name, dir_.string()));
  });
  if (!synced.ok()) {
    remove_quietly(manifest_temp);
    discard();
    return synced;
  }

  // 3. Rename one by one, keeping a hard link to each previous version until all succeeded.
  struct Done {
    fs::path final_file;
    bool had_previous = false;
    fs::path backup;  // a hard link to the previous version; empty if none or linking failed
  };
  std::vector<Done> done;
  auto cleanup_backups = [&done]() {
    for (const Done& d : done) {
      if (!d.backup.empty()) remove_quietly(d.backup);
    }
  };
  for (const Staged& s : staged_) {
    const fs::path final_file = dir_ / s.name;
    Done d{final_file, false, {}};
    struct stat info {};
    if (::lstat(final_file.c_str(), &info) == 0 && S_ISREG(info.st_mode)) {
      d.had_previous = true;
      fs::path backup = side_path(final_file, "bak");
      if (::link(final_file.c_str(), backup.c_str()) == 0) d.backup = std::move(backup);
    }
    if (::rename(s.temp.c_str(), final_file.c_str()) != 0) {
      const int err = errno;
      if (!d.backup.empty()) remove_quietly(d.backup);
      // Roll back in reverse order: the previous version returns, or a new file disappears. A
      // backup that cannot be renamed back stays on disk rather than being lost.
      for (auto it = done.rbegin(); it != done.rend(); ++it) {
        if (!it->backup.empty()) {
          (void)::rename(it->backup.c_str(), it->final_file.c_str());
        } else if (!it->had_previous) {
          remove_quietly(it->final_file);
        }
      }
      // The message first: discard() destroys `s`.
      Error error = fail(fmt::format("failed to commit \"{}\" in {}: failed to rename {} to {}: {}", s.name,
                                     dir_.string(), s.temp.filename().string(), s.name, errno_text(err)));
      remove_quietly(manifest_temp);
      discard();
      return error;
    }
    done.push_back(std::move(d));
  }
  cleanup_backups();

  // 4. The set replaces the previous set: its files that this set did not write go, and the
  //    manifest names this set. The new files are in place already, so a failure here leaves a
  //    complete new set (with, at worst, a stale old file and manifest).
  const std::vector<std::string> previous = read_manifest(dir_);
  std::set<std::string> current;
  for (const Staged& s : staged_) current.insert(s.name);
  staged_.clear();
  for (const std::string& name : previous) {
    if (current.count(name) != 0) continue;
    struct stat info {};
    const fs::path old = dir_ / name;
    if (::lstat(old.c_str(), &info) == 0 && S_ISREG(info.st_mode)) remove_quietly(old);
  }
  if (::rename(manifest_temp.c_str(), (dir_ / kOutputManifest).c_str()) != 0) {
    const int err = errno;
    remove_quietly(manifest_temp);
    return fail(fmt::format("failed to commit the outputs in {}: failed to rename {} to {}: {}", dir_.string(),
                            manifest_temp.filename().string(), kOutputManifest, errno_text(err)));
  }
  return fsync_dir(dir_).context("failed to commit the outputs in " + dir_.string());
}

Status write_staged_file(const fs::path& file, std::string_view bytes) {
  return write_new_file(file, bytes, false);  // its errors name the file
}

Status write_file_atomically(const fs::path& file, std::string_view bytes) {
  const fs::path temp = side_path(file, "tmp");
  if (Status st = write_new_file(temp, bytes, true); !st.ok()) {
    remove_quietly(temp);
    return st.error().context("failed to write " + file.string());
  }
  if (::rename(temp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    remove_quietly(temp);
    return fail(fmt::format("failed to write {}: failed to rename {}: {}", file.string(), temp.filename().string(),
                            errno_text(err)));
  }
  return fsync_dir(file.parent_path()).context("failed to write " + file.string());
}

}  // namespace ae::print
