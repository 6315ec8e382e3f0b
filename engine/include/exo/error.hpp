#pragma once
/// \file error.hpp
/// The one exception type the engine throws for bad input. Every message names the file, the
/// place in it (line, frame or byte offset) and the field, so a user can find the problem.
/// Thread contract: plain value type, safe to copy across threads.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace exo {

/// Where in an input a problem was found. Any member may be empty / unset (-1).
struct ErrorLocation {
  std::string file;          ///< path of the file (or a name for in-memory input)
  std::int64_t line = -1;    ///< 1-based text line
  std::int64_t frame = -1;   ///< 0-based sample / frame index
  std::int64_t offset = -1;  ///< byte offset in a binary file
  std::string field;         ///< column, parameter, marker or JSON field name
};

/// Bad input or impossible parameters. what() is a complete, human-readable message of the form
/// `file:line 12: field 'Fy1': not a number ("abc")`.
class InputError : public std::runtime_error {
 public:
  InputError(ErrorLocation where, const std::string& problem);
  const ErrorLocation& where() const noexcept { return where_; }
  /// The problem without the location prefix.
  const std::string& problem() const noexcept { return problem_; }

 private:
  ErrorLocation where_;
  std::string problem_;
};

/// Throws an InputError located at a frame (frame < 0: no frame) of a named input.
[[noreturn]] void throwFrameError(const std::string& file, const std::string& field,
                                  std::int64_t frame, const std::string& problem);

/// Formats the location prefix used by InputError ("file:line 12: field 'x'").
std::string formatLocation(const ErrorLocation& where);

}  // namespace exo
