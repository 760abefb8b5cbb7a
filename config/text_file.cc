#include "config/text_file.h"

#include <sys/stat.h>

#include <fstream>

#include "config/config_error.h"

namespace roadrig::config {
namespace {

[[noreturn]] void TooLarge(const std::string& path, std::uintmax_t size, std::uintmax_t limit,
                           const char* what) {
  throw ConfigError(path, "",
                    (size > limit ? std::to_string(size) : "more than " + std::to_string(limit)) +
                        " bytes, more than the limit of " + std::to_string(limit) + " for " + what);
}

}  // namespace

void CheckReadableFile(const std::string& path, std::uintmax_t limit, const char* what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw ConfigError(path, "", "no such file");
  if (!S_ISREG(st.st_mode)) {
    throw ConfigError(path, "", "not a regular file (a device, FIFO or folder): not read");
  }
  if (static_cast<std::uintmax_t>(st.st_size) > limit) {
    TooLarge(path, static_cast<std::uintmax_t>(st.st_size), limit, what);
  }
}

std::string ReadTextFile(const std::string& path, std::uintmax_t limit, const char* what) {
  CheckReadableFile(path, limit, what);
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ConfigError(path, "", "cannot open the file");
  std::string text;
  char buffer[1 << 16];
  while (file.read(buffer, sizeof buffer) || file.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(file.gcount()));
    if (text.size() > limit) TooLarge(path, 0, limit, what);
  }
  if (file.bad()) throw ConfigError(path, "", "cannot read the file");
  return text;
}

}  // namespace roadrig::config
