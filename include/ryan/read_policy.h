// Which files an input (a shot, a glTF) may make ryanrender read: regular files only, under
// the folder of the file that names them or under a folder the user allows (`--allow-read`).
// A farm renders files other people wrote; these rules keep such a file from reading the
// rest of the machine (docs/cli.md, "Security").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace ryan {

struct ReadPolicy {
  // Folders besides the naming file's own whose files may be read (`--allow-read DIR`).
  std::vector<std::filesystem::path> allowRead;
};

// What `name` (as the file in `folder` writes it: relative to `folder`, or absolute) leads to.
struct ResolvedInput {
  std::filesystem::path path;  // absolute, symlinks resolved: the file to open
  bool found = false;          // a regular file that may be read
  // Why it must not be read ("is outside ...", "is a FIFO, not a regular file"); empty when
  // it may, or when there is simply no such file (found == false). A refusal of a path outside
  // the allowed folders never depends on that path: it says nothing about files there.
  std::string refusal;
};

// Resolves `name` against `folder`. The path is checked against the allowed folders twice:
// as written (lexically normalised, so `..`, `a/../..` and absolute paths are caught before
// anything outside is looked at) and with its symlinks resolved (a link inside pointing out).
ResolvedInput resolveInput(const std::filesystem::path& folder, const std::string& name,
                           const ReadPolicy& policy);

// "a folder", "a FIFO", "a character device", "a block device", "a socket", "a symlink",
// "something that is not a regular file" for a path that exists and is not a regular file; empty
// for a regular file or a path that does not exist (symlinks followed).
std::string nonRegularKind(const std::filesystem::path& path);

// Reads the whole regular file `path`. Never blocks on a FIFO and never reads a device: the
// file is opened without blocking and checked to be regular before a byte is read, and at most
// its size is read. Returns false with the reason in `why` ("is a FIFO, not a regular file",
// "No such file or directory").
bool readRegularFile(const std::filesystem::path& path, std::vector<unsigned char>& out,
                     std::string& why);

}  // namespace ryan
