#include "config/whole_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace roadrig::config {

namespace {

bool Fail(const std::string& path, int errno_value, const std::string& temporary,
          std::string* error) {
  *error = "cannot write " + path + ": " + std::strerror(errno_value);
  if (!temporary.empty()) ::unlink(temporary.c_str());
  return false;
}

}  // namespace

bool WriteWholeFile(const std::string& path, std::string_view text, std::string* error) {
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return Fail(path, errno, "", error);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : ENOSPC;
      ::close(fd);
      return Fail(path, e, temporary, error);
    }
    done += static_cast<std::size_t>(n);
  }
  // close reports a write the file system could only fail late (NFS, a quota).
  if (::close(fd) != 0) return Fail(path, errno, temporary, error);
  if (::rename(temporary.c_str(), path.c_str()) != 0) return Fail(path, errno, temporary, error);
  return true;
}

}  // namespace roadrig::config
