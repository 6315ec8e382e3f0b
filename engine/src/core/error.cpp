#include "exo/error.hpp"

namespace exo {

std::string formatLocation(const ErrorLocation& w) {
  std::string s = w.file.empty() ? std::string("<input>") : w.file;
  if (w.line >= 0) s += ":line " + std::to_string(w.line);
  if (w.offset >= 0) s += ":byte " + std::to_string(w.offset);
  if (w.frame >= 0) s += ":frame " + std::to_string(w.frame);
  if (!w.field.empty()) s += ": field '" + w.field + "'";
  return s;
}

InputError::InputError(ErrorLocation where, const std::string& problem)
    : std::runtime_error(formatLocation(where) + ": " + problem),
      where_(std::move(where)),
      problem_(problem) {}

void throwFrameError(const std::string& file, const std::string& field, std::int64_t frame,
                     const std::string& problem) {
  ErrorLocation w;
  w.file = file;
  w.field = field;
  w.frame = frame;
  throw InputError(std::move(w), problem);
}

}  // namespace exo
