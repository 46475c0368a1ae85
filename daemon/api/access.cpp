// SPDX-License-Identifier: GPL-2.0-or-later
#include "daemon/api/access.h"

#include <sys/stat.h>

#include <charconv>

#include "common/files/read_file.h"

namespace ae::daemon {
namespace {

Error bad(const std::string& message) { return fail(ErrorKind::invalid_input, message); }

/// The permission bits as ls and chmod write them ("644").
std::string octal_mode(mode_t mode) {
  std::string s;
  for (int shift = 6; shift >= 0; shift -= 3) s += static_cast<char>('0' + ((mode >> shift) & 7));
  return s;
}

}  // namespace

Result<ListenAddress> parse_listen(std::string_view text) {
  const std::string quoted = "listen address \"" + std::string(text.substr(0, 100)) + "\"";
  ListenAddress a;
  std::string_view port;
  if (text.starts_with('[')) {
    const auto close = text.find(']');
    if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':')
      return bad(quoted + ": an IPv6 address is written [ADDRESS]:PORT");
    a.host = std::string(text.substr(1, close - 1));
    port = text.substr(close + 2);
  } else {
    const auto colon = text.rfind(':');
    if (colon == std::string_view::npos) return bad(quoted + ": expected HOST:PORT, e.g. 127.0.0.1:8470");
    a.host = std::string(text.substr(0, colon));
    port = text.substr(colon + 1);
    if (a.host.find(':') != std::string::npos) return bad(quoted + ": an IPv6 address is written [ADDRESS]:PORT");
  }
  if (a.host.empty()) return bad(quoted + ": no host (127.0.0.1 for this machine only, 0.0.0.0 for all)");
  for (char c : a.host)
    if (c <= ' ' || c == '/' || c == '[' || c == ']' || static_cast<unsigned char>(c) >= 0x7f)
      return bad(quoted + ": the host has a character no address has");
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), a.port);
  if (port.empty() || ec != std::errc{} || end != port.data() + port.size() || a.port < 0 || a.port > 65535)
    return bad(quoted + ": the port must be a number 0-65535");
  return a;
}

bool is_loopback(std::string_view host) {
  return host == "localhost" || host == "::1" ||
         (host.starts_with("127.") && host.find_first_not_of("0123456789.") == std::string_view::npos);
}

Result<std::string> read_token_file(const std::filesystem::path& file) {
  const std::string what = "token file \"" + file.string() + "\"";
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0 && S_ISREG(st.st_mode) && (st.st_mode & S_IROTH) != 0)
    return bad(what + " is readable by everyone (mode " + octal_mode(st.st_mode) + "): chmod 600 it (640 for a group)");
  auto text = files::read_file(file, kMaxTokenFileBytes);
  if (!text) return text.error().context("bearer token");
  const auto first = text->find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return bad(what + " is empty: put one line of random text in it");
  const auto last = text->find_last_not_of(" \t\r\n");
  std::string token = text->substr(first, last - first + 1);
  for (char c : token)
    if (static_cast<unsigned char>(c) < 0x21 || static_cast<unsigned char>(c) > 0x7e)
      return bad(what + ": the token must be one word of printable ASCII (e.g. openssl rand -hex 32)");
  return token;
}

Result<std::optional<std::string>> required_token(const ListenAddress& listen,
                                                  const std::optional<std::filesystem::path>& token_file) {
  if (token_file) {
    auto token = read_token_file(*token_file);
    if (!token) return token.error();
    return std::optional<std::string>{*token};
  }
  if (is_loopback(listen.host)) return std::optional<std::string>{};
  return bad("the API listens on " + listen.host +
             ", which other machines reach: it needs [api] token_file "
             "(a file, mode 600, holding the bearer token), or listen on 127.0.0.1");
}

}  // namespace ae::daemon
