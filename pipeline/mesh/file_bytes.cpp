// SPDX-License-Identifier: GPL-2.0-or-later
#include "pipeline/mesh/file_bytes.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace ae::mesh {

Result<std::string> read_file_bytes(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    return fail(fmt::format("failed to open \"{}\": is a directory", file.string()));
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f{std::fopen(file.c_str(), "rb"), &std::fclose};
  if (!f) return fail(fmt::format("failed to open \"{}\": {}", file.string(), std::strerror(errno)));
  std::string bytes;
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec) bytes.reserve(static_cast<std::size_t>(size));
  char chunk[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(chunk, 1, sizeof chunk, f.get());
    bytes.append(chunk, n);
    if (n < sizeof chunk) break;
  }
  if (std::ferror(f.get()) != 0)
    return fail(fmt::format("failed to read \"{}\": {}", file.string(), std::strerror(errno)));
  return bytes;
}

}  // namespace ae::mesh
