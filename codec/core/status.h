// Errors as values: Status carries a code and a human-readable detail; Expected<T> is a value
// or a Status. The CLI maps codes to exit codes, the studio shows the message.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace edmc {

enum class ErrorCode {
  kOk = 0,
  kUsage,          // wrong flags or arguments (CLI exit 1)
  kBadInput,       // unreadable or malformed mesh / sequence (exit 2)
  kCorruptStream,  // truncated, corrupt or unsupported .edm stream (exit 3)
  kIoError,        // cannot write an output (exit 4)
  kCancelled,      // the caller asked to stop
  kInternal,       // a bug or an exhausted resource
};

class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(ErrorCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return {}; }
  bool ok() const { return code_ == ErrorCode::kOk; }
  ErrorCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // Prefixes context ("frame 12: ") so the detail travels up without being lost.
  Status WithContext(const std::string& context) const {
    return ok() ? *this : Status(code_, context + ": " + message_);
  }

 private:
  ErrorCode code_ = ErrorCode::kOk;
  std::string message_;
};

inline Status UsageError(std::string m) { return {ErrorCode::kUsage, std::move(m)}; }
inline Status BadInput(std::string m) { return {ErrorCode::kBadInput, std::move(m)}; }
inline Status CorruptStream(std::string m) { return {ErrorCode::kCorruptStream, std::move(m)}; }
inline Status IoError(std::string m) { return {ErrorCode::kIoError, std::move(m)}; }
inline Status Cancelled() { return {ErrorCode::kCancelled, "cancelled"}; }
inline Status InternalError(std::string m) { return {ErrorCode::kInternal, std::move(m)}; }

// A value or the Status that explains why there is none.
template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}  // NOLINT: implicit by design
  Expected(Status status) : v_(std::move(status)) {}  // NOLINT: must not be ok()

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }
  const Status& status() const {
    static const Status kOk;
    return ok() ? kOk : std::get<Status>(v_);
  }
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

}  // namespace edmc

#define EDMC_CONCAT_INNER(a, b) a##b
#define EDMC_CONCAT(a, b) EDMC_CONCAT_INNER(a, b)

// Returns the Status of `expr` from the enclosing function if it is an error.
#define EDMC_RETURN_IF_ERROR(expr)              \
  do {                                          \
    ::edmc::Status edmc_status_ = (expr);       \
    if (!edmc_status_.ok()) return edmc_status_; \
  } while (0)

// `lhs = value of expr`, or returns its Status. lhs may declare: EDMC_ASSIGN_OR_RETURN(auto m, f()).
#define EDMC_ASSIGN_OR_RETURN(lhs, expr) \
  EDMC_ASSIGN_OR_RETURN_IMPL(EDMC_CONCAT(edmc_expected_, __LINE__), lhs, expr)
#define EDMC_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                               \
  if (!tmp.ok()) return tmp.status();              \
  lhs = std::move(tmp).value()
