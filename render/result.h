// render/'s own tiny error-as-value types. render/ stays independent of codec/ (it knows meshes
// as plain arrays), so it does not reuse codec/core/status.h; the studio converts at its boundary.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace edmc::render {

// What went wrong, worded for a person: names the object and the field at fault.
struct Error {
  std::string message;
};

// Success, or an Error.
class [[nodiscard]] Status {
 public:
  Status() = default;  // success
  Status(Error error) : error_(std::move(error.message)), ok_(false) {}
  static Status Ok() { return {}; }

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  // Empty on success.
  const std::string& error() const { return error_; }

 private:
  std::string error_;
  bool ok_ = true;
};

// A value of type T, or an Error. Accessing value() of a failed result is a programming error.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}
  Result(Error error) : state_(std::move(error)) {}

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & {
    assert(ok());
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(state_));
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  // Empty on success.
  const std::string& error() const {
    static const std::string kNone;
    return ok() ? kNone : std::get<1>(state_).message;
  }
  Status status() const { return ok() ? Status::Ok() : Status(std::get<1>(state_)); }

 private:
  std::variant<T, Error> state_;
};

}  // namespace edmc::render
