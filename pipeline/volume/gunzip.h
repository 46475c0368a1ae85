// SPDX-License-Identifier: GPL-2.0-or-later
// In-memory gunzip (one gzip member or several concatenated), the first step of reading an
// InVesalius .inv3 project, which is a gzip-compressed tar.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "firmware_iface/core/result.h"

namespace ae::volume {

/// The largest inflated size gunzip accepts unless told otherwise (4 GiB; the Debian head
/// example inflates to about 45 MB).
inline constexpr std::size_t default_max_inflated_bytes = std::size_t{1} << 32;

/// Inflate a gzip stream held in memory.
/// @param[in] gz         the compressed bytes (RFC 1952; concatenated members are joined)
/// @param[in] size_hint  expected inflated size in bytes, 0 if unknown (only reserves memory)
/// @param[in] max_bytes  refuse streams that inflate to more (a gzip bomb stops here)
/// @return the inflated bytes, or an error without file context ("not a gzip stream",
///         "truncated gzip stream after N inflated bytes", "corrupt gzip stream: <zlib message>",
///         "gzip stream inflates to more than the limit of N bytes");
///         callers prepend the file
[[nodiscard]] Result<std::string> gunzip(std::string_view gz, std::size_t size_hint = 0,
                                         std::size_t max_bytes = default_max_inflated_bytes);

}  // namespace ae::volume
