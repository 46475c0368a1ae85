// SPDX-License-Identifier: GPL-2.0-or-later
// The project-wide error type. It lives in the lowest layer because every area needs it and
// this layer depends on the standard library alone.
//
// Errors carry a context chain: each level says what it was doing, outermost first,
//   "failed to load layer "bones": failed to read Model_299_Pelvis.vtk: line 5: bad POINTS count"
// Messages are lowercase and have no final full stop. Exceptions are for process edges only.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace ae {

/// What kind of failure an error is, so callers decide without parsing messages: a writer
/// reopens a link on `device_gone`, an executable exits 2 on `invalid_input` and `not_found`.
/// Context added on the way up keeps the kind of the innermost error.
enum class ErrorKind {
  failed,         // anything else (the default)
  invalid_input,  // a file, flag, config or reply that is malformed or out of range
  not_found,      // a file, device, key or name that does not exist
  device_gone,    // a device that was there and is not any more (unplugged, connection dropped)
  timeout,        // no answer in time
  io,             // the operating system refused a read or write (disk full, permission, EIO)
};

[[nodiscard]] constexpr const char* to_string(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::failed: return "failed";
    case ErrorKind::invalid_input: return "invalid input";
    case ErrorKind::not_found: return "not found";
    case ErrorKind::device_gone: return "device gone";
    case ErrorKind::timeout: return "timeout";
    case ErrorKind::io: return "i/o error";
  }
  return "failed";
}

class Error {
 public:
  explicit Error(std::string message) : message_{std::move(message)} {}
  Error(ErrorKind kind, std::string message) : kind_{kind}, message_{std::move(message)} {}

  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] ErrorKind kind() const { return kind_; }

  /// A copy with `what` prepended: "what: message"; the kind stays.
  [[nodiscard]] Error context(const std::string& what) const { return Error{kind_, what + ": " + message_}; }

 private:
  ErrorKind kind_ = ErrorKind::failed;
  std::string message_;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_{std::move(value)} {}        // NOLINT(google-explicit-constructor)
  Result(Error error) : data_{std::move(error)} {}    // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }

  [[nodiscard]] T& value() & { return std::get<T>(data_); }
  [[nodiscard]] const T& value() const& { return std::get<T>(data_); }
  [[nodiscard]] T&& value() && { return std::get<T>(std::move(data_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  [[nodiscard]] const Error& error() const { return std::get<Error>(data_); }

  /// The same result with `what` prepended to the error, if it is one.
  [[nodiscard]] Result context(const std::string& what) && {
    if (ok()) return std::move(*this);
    return error().context(what);
  }

 private:
  std::variant<T, Error> data_;
};

template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_{std::move(error)} {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  [[nodiscard]] const Error& error() const { return *error_; }

  [[nodiscard]] Result context(const std::string& what) && {
    if (ok()) return {};
    return error_->context(what);
  }

 private:
  std::optional<Error> error_;
};

using Status = Result<void>;

/// A success value for `Status`.
inline Status ok() { return {}; }

/// Shorthand for an error value: `return fail("failed to open " + path);`
inline Error fail(std::string message) { return Error{std::move(message)}; }
/// The same with a kind: `return fail(ErrorKind::not_found, "failed to open " + path);`
inline Error fail(ErrorKind kind, std::string message) { return Error{kind, std::move(message)}; }

}  // namespace ae

/// Propagate an error from a Status/Result expression, adding context.
///   AE_TRY(write_all(file), "failed to write " + path);
#define AE_TRY(expr, what)                                          \
  do {                                                              \
    auto ae_try_result_ = (expr);                                   \
    if (!ae_try_result_.ok()) return ae_try_result_.error().context(what); \
  } while (false)
