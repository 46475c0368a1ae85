// SPDX-License-Identifier: GPL-2.0-or-later
#include "common/files/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "common/files/unique_fd.h"

namespace ae::files {

namespace {

const char* kind_of_mode(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

// What stat's errno says about a path, and the kind of error it is.
std::pair<ErrorKind, std::string> stat_failure(int err) {
  switch (err) {
    case ENOENT: return {ErrorKind::not_found, "no such file"};
    case ENOTDIR: return {ErrorKind::not_found, "no such file (a parent is not a folder)"};
    case ELOOP: return {ErrorKind::invalid_input, "is a symlink loop"};
    case ENAMETOOLONG: return {ErrorKind::invalid_input, "the name is too long"};
    default: return {ErrorKind::io, std::strerror(err)};
  }
}

Error read_error(const std::filesystem::path& file, ErrorKind kind, const std::string& what) {
  return fail(kind, fmt::format("failed to read \"{}\": {}", file.string(), what));
}

}  // namespace

std::string describe_path(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR) return "missing";
    if (err == ELOOP) return "a symlink loop";
    return fmt::format("unreadable ({})", std::strerror(err));
  }
  return kind_of_mode(st.st_mode);
}

Result<std::string> read_file(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    const auto [kind, what] = stat_failure(errno);
    return read_error(file, kind, what);
  }
  if (!S_ISREG(st.st_mode))
    return read_error(file, ErrorKind::invalid_input, fmt::format("is {}, not a regular file", kind_of_mode(st.st_mode)));
  const auto too_big = [&](std::uintmax_t size) {
    return read_error(file, ErrorKind::invalid_input,
                      fmt::format("is {} bytes, more than the limit of {} bytes", size, max_bytes));
  };
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) return too_big(static_cast<std::uintmax_t>(st.st_size));

  // O_NONBLOCK: if the path was swapped for a FIFO since the stat, open does not wait for a writer.
  const UniqueFd fd{::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (fd.get() < 0) {
    const int err = errno;
    if (err == EACCES) return read_error(file, ErrorKind::io, "permission denied");
    const auto [kind, what] = stat_failure(err);
    return read_error(file, kind, what);
  }
  if (::fstat(fd.get(), &st) != 0) return read_error(file, ErrorKind::io, std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    return read_error(file, ErrorKind::invalid_input, fmt::format("is {}, not a regular file", kind_of_mode(st.st_mode)));
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) return too_big(static_cast<std::uintmax_t>(st.st_size));

  std::string bytes;
  bytes.resize(static_cast<std::size_t>(st.st_size));
  std::size_t have = 0;
  for (;;) {
    if (have == bytes.size()) {
      // The file grew since fstat (or st_size was 0, as in /proc): read on in chunks, within the limit.
      if (bytes.size() >= max_bytes) {
        char probe = 0;
        const ssize_t n = ::read(fd.get(), &probe, 1);
        if (n == 0) break;
        if (n > 0) return too_big(bytes.size() + 1);
        if (errno == EINTR) continue;
        return read_error(file, ErrorKind::io, std::strerror(errno));
      }
      bytes.resize(std::min<std::uintmax_t>(max_bytes, bytes.size() + (std::size_t{1} << 16)));
    }
    const ssize_t n = ::read(fd.get(), bytes.data() + have, bytes.size() - have);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      return read_error(file, ErrorKind::io, std::strerror(errno));
    }
    have += static_cast<std::size_t>(n);
  }
  bytes.resize(have);
  return bytes;
}

}  // namespace ae::files
