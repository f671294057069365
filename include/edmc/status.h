// edmc public API: errors as values. Every call that can fail returns a Status, or a Result<T>
// holding either its value or the Status that explains why there is none. The messages are the
// ones the edmc CLI prints after "edmc: error: ".
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace edmc::api {

enum class ErrorCode {
  kOk = 0,
  kUsage,          // invalid options (the CLI's exit code 1)
  kBadInput,       // missing, unreadable or malformed mesh or sequence (2)
  kCorruptStream,  // truncated, corrupt or unsupported .edm stream (3)
  kIoError,        // an output cannot be written (4)
  kCancelled,      // Progress::Cancel() was called (5)
  kInternal,       // a bug or an exhausted resource (6)
};

class Status {
 public:
  Status() = default;
  Status(ErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}
  bool ok() const { return code_ == ErrorCode::kOk; }
  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }
  // The exit code `edmc` gives for this error (0 when ok).
  int exit_code() const { return int(code_); }

 private:
  ErrorCode code_ = ErrorCode::kOk;
  std::string message_;
};

template <typename T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT: implicit by design
  Result(Status status) : v_(std::move(status)) {}   // NOLINT: must not be ok()
  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  // Ok when there is a value.
  Status status() const { return ok() ? Status() : std::get<Status>(v_); }
  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::variant<T, Status> v_;
};

}  // namespace edmc::api
