// SPDX-License-Identifier: GPL-2.0-or-later
#include "controller/transport/transport_errors.h"

#include <cerrno>
#include <cstring>

namespace ae::controller {

namespace {

struct ErrnoText {
  int err;
  const char* name;
  const char* reason;
};

constexpr ErrnoText kErrnos[] = {
    {ENODEV, "ENODEV", "device gone"},
    {ENXIO, "ENXIO", "device gone"},
    {ENOENT, "ENOENT", "no such device"},
    {EACCES, "EACCES", "permission denied"},
    {EPERM, "EPERM", "permission denied"},
    {EBUSY, "EBUSY", "device busy"},
    {EIO, "EIO", "input/output error"},
    {EPIPE, "EPIPE", "request rejected by the device"},
    {ETIMEDOUT, "ETIMEDOUT", "timed out"},
    {EAGAIN, "EAGAIN", "try again"},
    {EINVAL, "EINVAL", "invalid argument"},
    {ECONNRESET, "ECONNRESET", "connection reset"},
    {ECONNREFUSED, "ECONNREFUSED", "connection refused"},
    {EBADF, "EBADF", "not open"},
    {EOVERFLOW, "EOVERFLOW", "reply too long"},
    {EPROTO, "EPROTO", "protocol error"},
    {ESHUTDOWN, "ESHUTDOWN", "device shut down"},
};

const ErrnoText* find(int err) {
  for (const auto& e : kErrnos)
    if (e.err == err) return &e;
  return nullptr;
}

}  // namespace

std::string errno_name(int err) {
  if (const auto* e = find(err)) return e->name;
  return "errno " + std::to_string(err);
}

std::string errno_reason(int err) {
  if (const auto* e = find(err)) return std::string(e->reason) + " (" + e->name + ")";
  if (err == 0) return "unknown error";
  return std::string(std::strerror(err)) + " (" + errno_name(err) + ")";
}

ErrorKind errno_kind(int err) {
  switch (err) {
    case ENODEV: case ENXIO: case ENOENT: case ESHUTDOWN: case EBADF: case ECONNRESET:
      return ErrorKind::device_gone;
    case ETIMEDOUT: return ErrorKind::timeout;
    case EIO: case EPROTO: case EOVERFLOW: return ErrorKind::io;
    default: return ErrorKind::failed;
  }
}

Error hid_io_error(std::string_view operation, std::string_view device, int err,
                   std::string_view library_message) {
  std::string text = "failed to " + std::string(operation) + " " + std::string(device) + ": ";
  if (err != 0) {
    text += errno_reason(err);
    // hidapi often repeats strerror(); keep its text only when it says something else.
    const std::string plain = std::strerror(err);
    if (!library_message.empty() && library_message.find(plain) == std::string_view::npos &&
        library_message != "Success")
      text += ": " + std::string(library_message);
  } else if (!library_message.empty()) {
    text += std::string(library_message);
  } else {
    text += "unknown error";
  }
  return fail(errno_kind(err), text);
}

}  // namespace ae::controller
