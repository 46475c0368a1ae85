// SPDX-License-Identifier: GPL-2.0-or-later
#include <httplib.h>

#include "common/files/read_file.h"
#include "controller/cli/daemon_client.h"

namespace ae::controller::cli {
namespace {

/// httplib's failure in words a technician reads ("Connection" alone says little).
std::string describe(httplib::Error e) {
  switch (e) {
    case httplib::Error::Connection: return "connection refused or unreachable";
    case httplib::Error::ConnectionTimeout: return "connecting timed out";
    case httplib::Error::Read: return "no answer in time";
    case httplib::Error::Write: return "the request could not be sent";
    case httplib::Error::SSLConnection:
    case httplib::Error::SSLServerVerification: return "TLS failed (edutainerd serves plain http)";
    default: return httplib::to_string(e);
  }
}

}  // namespace

Result<HttpReply> daemon_request(const DaemonArgs& args, const std::string& method, const std::string& path,
                                 const std::string& body) {
  if (auto url = check_api_url(args.api); !url.ok()) return url.error();
  httplib::Client client(args.api);
  if (!client.is_valid()) return fail(ErrorKind::invalid_input, "--api \"" + args.api + "\" is not a URL it can use");
  client.set_connection_timeout(3);
  client.set_read_timeout(10);
  client.set_write_timeout(10);
  client.set_url_encode(false);  // the station segment is encoded already (encode_path_segment)
  if (args.token_file) {
    auto text = files::read_file(*args.token_file, 4096);
    if (!text) return text.error().context("--token-file");
    const auto first = text->find_first_not_of(" \t\r\n");
    if (first == std::string::npos)
      return fail(ErrorKind::invalid_input, "--token-file \"" + args.token_file->string() + "\" is empty");
    const auto last = text->find_last_not_of(" \t\r\n");
    client.set_bearer_token_auth(text->substr(first, last - first + 1));
  }
  httplib::Result r = method == "GET" ? client.Get(path) : client.Post(path, body, "application/json");
  if (!r)
    return fail(ErrorKind::failed, "no edutainerd answers at " + args.api + " (" + describe(r.error()) +
                                       "): is it running, and is this its [api] listen address? (--api URL)");
  return HttpReply{r->status, r->body};
}

}  // namespace ae::controller::cli
