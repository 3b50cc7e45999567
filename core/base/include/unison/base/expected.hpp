#pragma once
// Expected<T>: a value or an Error that says what went wrong and where.
// g++ 12 has no std::expected in C++20, so we keep this small one.

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace unison {

/// What went wrong and where (file:line, token offset, ...), ready to print for a person.
struct Error {
  std::string message;  ///< e.g. "unexpected ')' at offset 17"
  std::string where{};  ///< e.g. "formations/normal.conf:12" or "" when the caller adds it

  [[nodiscard]] std::string to_string() const { return where.empty() ? message : where + ": " + message; }
  friend bool operator==(const Error&, const Error&) = default;
};

/// Tag for constructing an Expected in the error state: `return unexpected("bad token");`
struct Unexpected {
  Error error;
};
inline Unexpected unexpected(std::string message, std::string where = {}) {
  return Unexpected{Error{std::move(message), std::move(where)}};
}
inline Unexpected unexpected(Error e) { return Unexpected{std::move(e)}; }

template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}         // NOLINT: implicit like std::expected
  Expected(Unexpected u) : state_(std::move(u.error)) {}  // NOLINT

  [[nodiscard]] bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  T& value() & {
    assert(has_value());
    return std::get<0>(state_);
  }
  const T& value() const& {
    assert(has_value());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(has_value());
    return std::get<0>(std::move(state_));
  }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  [[nodiscard]] const Error& error() const {
    assert(!has_value());
    return std::get<1>(state_);
  }
  template <typename U>
  T value_or(U&& fallback) const& {
    return has_value() ? value() : static_cast<T>(std::forward<U>(fallback));
  }

 private:
  std::variant<T, Error> state_;
};

/// Expected<void>: success or an Error.
template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(Unexpected u) : error_(std::move(u.error)), ok_(false) {}  // NOLINT
  [[nodiscard]] bool has_value() const { return ok_; }
  explicit operator bool() const { return ok_; }
  [[nodiscard]] const Error& error() const {
    assert(!ok_);
    return error_;
  }

 private:
  Error error_{};
  bool ok_ = true;
};

}  // namespace unison
