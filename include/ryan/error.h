// Errors: how every stage reports bad input (exit code 2) and failures (exit code 1).
#pragma once

#include <fmt/format.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ryan {

// Where in an input file a value came from. Lines and columns are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;  // as the user named it (shot file, glTF file)
  int line = 0;
  int column = 0;
  std::string key;  // dotted shot-file key, e.g. "render.samples"; empty when not a key

  // "shot.yaml:12:5: key 'render.samples'" / "model.glb" / "shot.yaml:3:1"
  std::string str() const {
    std::string s = file;
    if (line > 0) s += fmt::format(":{}:{}", line, column > 0 ? column : 1);
    if (!key.empty()) s += fmt::format(": key '{}'", key);
    return s;
  }
};

// Bad input from the user: a broken or unsupported file, an invalid value, a missing file,
// a degenerate camera. The message is complete and names the file; the CLI prints it as is
// and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  InputError(const SourceLocation& where, const std::string& what)
      : std::runtime_error(where.str() + ": " + what) {}
};

// Anything else that stops a render (I/O failure, out of memory, internal error): exit code 1.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ryan
