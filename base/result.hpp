#pragma once
// Result<T>: a value, or an error message naming what was wrong. Parsers at the edges of the
// program (FEN, moves, command input) return it instead of printing or throwing.

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace rookie {

struct Error {
    std::string message;
};

template <class T>
class [[nodiscard]] Result {
  public:
    Result(T value) : state_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
    Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

    [[nodiscard]] bool ok() const { return std::holds_alternative<T>(state_); }
    explicit operator bool() const { return ok(); }

    [[nodiscard]] const T& value() const {
        assert(ok());
        return std::get<T>(state_);
    }
    [[nodiscard]] const T& operator*() const { return value(); }
    [[nodiscard]] const T* operator->() const { return &value(); }

    [[nodiscard]] const std::string& error() const {
        assert(!ok());
        return std::get<Error>(state_).message;
    }

  private:
    std::variant<T, Error> state_;
};

}  // namespace rookie
