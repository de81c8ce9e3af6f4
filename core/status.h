// SPDX-License-Identifier: Apache-2.0
#pragma once
// Status: the result every core function returns (in the manner of
// OpenImageIO's ImageBufAlgo, which returns bool and leaves an error message).
// A failed Status carries a message that names what was wrong — the file,
// layer, frame or parameter — so callers can report it unchanged.
//
// Error is the exception thrown where a Status cannot be returned (inside an
// effect's render); the OFX boundary catches it and reports its message.

#include <stdexcept>
#include <string>
#include <utility>

namespace celfx {

enum class StatusCode {
  Ok = 0,
  Failed,      ///< generic failure
  BadInput,    ///< missing/corrupt file, missing layer, NaN, mismatched sizes
  BadParam,    ///< unknown parameter or value out of range
  Aborted,     ///< the host or user asked to stop
  OutOfMemory,
};

class [[nodiscard]] Status {
 public:
  Status() = default;
  static Status ok() { return Status(); }
  static Status error(std::string message, StatusCode code = StatusCode::Failed) {
    return Status(code, std::move(message));
  }
  static Status bad_input(std::string message) { return error(std::move(message), StatusCode::BadInput); }
  static Status bad_param(std::string message) { return error(std::move(message), StatusCode::BadParam); }
  static Status aborted() { return error("aborted", StatusCode::Aborted); }

  bool is_ok() const { return code_ == StatusCode::Ok; }
  explicit operator bool() const { return is_ok(); }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}
  StatusCode code_ = StatusCode::Ok;
  std::string message_;
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, StatusCode code = StatusCode::Failed)
      : std::runtime_error(message), code_(code) {}
  explicit Error(const Status& s) : std::runtime_error(s.message()), code_(s.code()) {}
  StatusCode code() const { return code_; }

 private:
  StatusCode code_;
};

/// Throws Error when `s` failed; for code that reports through exceptions.
inline void throw_if_failed(const Status& s) {
  if (!s.is_ok()) throw Error(s);
}

}  // namespace celfx
