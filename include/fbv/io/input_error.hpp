// Errors in user input (model, URDF, gains, expressions): every message names the file, the
// line and column where there is one, what is wrong and what to do. CLI commands map this to
// exit code 3 (fbv/exit_codes.hpp) and print what() on one line.
#pragma once

#include <stdexcept>
#include <string>

namespace fbv {

struct SourceLocation {
  std::string file;  // as the user named it
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based; 0 when unknown
  std::string context;  // e.g. "suspension.stiffness[1][2]"
  // The column counts within `context` (an expression's text), not within the file's line:
  // it is then left out of the file:line:column prefix (the message states it).
  bool column_in_context = false;
};

class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message)
      : std::runtime_error(format(where, message)), where_(std::move(where)) {}
  const SourceLocation& where() const { return where_; }

  static std::string format(const SourceLocation& w, const std::string& message) {
    std::string s = w.file.empty() ? std::string("<input>") : w.file;
    if (w.line > 0) s += ":" + std::to_string(w.line);
    if (w.line > 0 && w.column > 0 && !w.column_in_context) s += ":" + std::to_string(w.column);
    s += ": ";
    if (!w.context.empty()) s += w.context + ": ";
    return s + message;
  }

 private:
  SourceLocation where_;
};

}  // namespace fbv
