// Confined reading of the files an input names (ryan/read_policy.h). In ryan_scene because
// the glTF loader is its first user and every stage that reads input links it.
#include "ryan/read_policy.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace ryan {

namespace fs = std::filesystem;

namespace {

// `p` is `root` or inside it, comparing whole path elements ("/a/bc" is not under "/a/b").
bool under(const fs::path& p, const fs::path& root) {
  auto [r, q] = std::mismatch(root.begin(), root.end(), p.begin(), p.end());
  return r == root.end() || (std::next(r) == root.end() && r->empty());
}

fs::path lexical(const fs::path& p) {
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  return (ec ? p : abs).lexically_normal();
}

fs::path resolved(const fs::path& p) {
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(lexical(p), ec);
  return ec ? lexical(p) : real;
}

bool underAny(const fs::path& p, const std::vector<fs::path>& roots) {
  return std::any_of(roots.begin(), roots.end(), [&](const fs::path& r) { return under(p, r); });
}

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symlink";
  return "something that is not a regular file";
}

constexpr const char* kOutside =
    "is outside the folder of the file that names it (only files there and under --allow-read "
    "folders are read)";

}  // namespace

ResolvedInput resolveInput(const fs::path& folder, const std::string& name,
                           const ReadPolicy& policy) {
  ResolvedInput out;
  if (name.empty() || name.find('\0') != std::string::npos) {
    out.refusal = "is not a file name";
    return out;
  }
  // Each allowed folder as written and with its symlinks resolved.
  std::vector<fs::path> written{lexical(folder)}, real{resolved(folder)};
  for (const fs::path& dir : policy.allowRead) {
    written.push_back(lexical(dir));
    real.push_back(resolved(dir));
  }
  fs::path p(name);
  if (p.is_relative()) p = real.front() / p;
  p = p.lexically_normal();
  // First as written: nothing outside is looked at, so the answer tells nothing about it.
  if (!underAny(p, written) && !underAny(p, real)) {
    out.refusal = kOutside;
    return out;
  }
  std::error_code ec;
  out.path = fs::weakly_canonical(p, ec);
  if (ec) {
    out.refusal = "cannot be resolved (" + ec.message() + ")";
    return out;
  }
  if (!underAny(out.path, real)) {  // a symlink inside that points out
    out.refusal = std::string(kOutside) + "; it is a symbolic link that leads out";
    return out;
  }
  const std::string kind = nonRegularKind(out.path);
  if (!kind.empty())
    out.refusal = "is " + kind + ", not a regular file";
  else
    out.found = fs::exists(out.path, ec);
  return out;
}

std::string nonRegularKind(const fs::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || S_ISREG(st.st_mode)) return {};
  return kindOf(st.st_mode);
}

bool readRegularFile(const fs::path& path, std::vector<unsigned char>& out, std::string& why) {
  out.clear();
  // Stat first: opening some devices has effects of its own; then open without blocking (a
  // FIFO swapped in meanwhile must not wait for a writer) and check again on the descriptor.
  if (const std::string kind = nonRegularKind(path); !kind.empty()) {
    why = "is " + kind + ", not a regular file";
    return false;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    why = std::strerror(errno);
    return false;
  }
  struct stat st {};
  bool ok = ::fstat(fd, &st) == 0;
  if (!ok) {
    why = std::strerror(errno);
  } else if (!S_ISREG(st.st_mode)) {
    why = "is " + kindOf(st.st_mode) + ", not a regular file";
    ok = false;
  } else {
    // At most the size stat gave: a file that grows while we read cannot make us read forever.
    out.resize(std::size_t(st.st_size));
    std::size_t done = 0;
    while (done < out.size()) {
      const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        why = std::strerror(errno);
        ok = false;
        break;
      }
      if (n == 0) break;  // shrank meanwhile
      done += std::size_t(n);
    }
    out.resize(done);
  }
  ::close(fd);
  if (!ok) out.clear();
  return ok;
}

}  // namespace ryan
