#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "common/errors.h"

namespace bedlab::io {

namespace fs = std::filesystem;

std::string temp_path_for(const std::string& path) {
  fs::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".tmp")).string();
}

void fsync_path(const std::string& path, bool directory) {
  int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) throw InputError(path, std::string("cannot open for fsync: ") + std::strerror(errno));
  int rc = ::fsync(fd);
  int err = errno;
  ::close(fd);
  // Some file systems refuse fsync on directories (EINVAL); the rename is still atomic there.
  if (rc != 0 && !(directory && (err == EINVAL || err == EBADF)))
    throw InputError(path, std::string("fsync failed: ") + std::strerror(err));
}

void replace_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::string temp = temp_path_for(path);
  try {
    write(temp);
    fsync_path(temp);
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec) throw InputError(path, "cannot replace with the new file: " + ec.message());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
  fs::path dir = fs::path(path).parent_path();
  fsync_path(dir.empty() ? "." : dir.string(), true);
}

void write_text_atomic(const std::string& path, const std::string& text) {
  replace_atomically(path, [&](const std::string& temp) {
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) throw InputError(path, std::string("cannot create file: ") + std::strerror(errno));
    std::size_t written = std::fwrite(text.data(), 1, text.size(), f);
    int close_rc = std::fclose(f);
    if (written != text.size() || close_rc != 0)
      throw InputError(path, std::string("cannot write file: ") + std::strerror(errno));
  });
}

}  // namespace bedlab::io
