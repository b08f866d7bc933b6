// Which files of a folder were opened, read or written while a test ran (inotify): the
// hostile-input tests assert that nothing outside the allowed folders was touched. inotify
// sees every process's access, the CLI's too, and works for root, whom permissions do not stop.
#pragma once

#include <gtest/gtest.h>
#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace ryan::test {

class FolderWatch {
 public:
  // Watches the files directly in `dir` (and `dir` itself).
  explicit FolderWatch(const std::filesystem::path& dir) : dir_(dir) {
    fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    if (fd_ < 0 || inotify_add_watch(
                       fd_, dir.c_str(),
                       IN_OPEN | IN_ACCESS | IN_MODIFY | IN_CREATE | IN_DELETE | IN_MOVED_TO) < 0)
      ADD_FAILURE() << "cannot watch " << dir;
  }
  ~FolderWatch() {
    if (fd_ >= 0) ::close(fd_);
  }
  FolderWatch(const FolderWatch&) = delete;
  FolderWatch& operator=(const FolderWatch&) = delete;

  // What happened since the watch began (or the last call): "open x.bin", "create y", ...
  // Opening the folder itself (listing it) is not counted: resolving paths never does it, and
  // no file's content is read that way.
  std::vector<std::string> events() {
    std::vector<std::string> out;
    alignas(inotify_event) char buf[8192];
    pollfd p{fd_, POLLIN, 0};
    while (fd_ >= 0 && ::poll(&p, 1, 50) > 0) {
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t at = 0; at < n;) {
        const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
        at += ssize_t(sizeof(inotify_event) + e->len);
        const std::string name = e->len ? std::string(e->name) : std::string();
        if (name.empty() && (e->mask & IN_ISDIR)) continue;
        const char* what = e->mask & IN_OPEN     ? "open"
                           : e->mask & IN_ACCESS ? "read"
                           : e->mask & IN_MODIFY ? "write"
                           : e->mask & IN_CREATE ? "create"
                           : e->mask & IN_DELETE ? "delete"
                                                 : "move";
        out.push_back(std::string(what) + " " + (name.empty() ? dir_.string() : name));
      }
    }
    return out;
  }

 private:
  std::filesystem::path dir_;
  int fd_ = -1;
};

}  // namespace ryan::test
