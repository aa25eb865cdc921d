#include "sdpd/io/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "sdpd/core/error.hpp"

namespace sdpd {
namespace {

void fsyncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw IoError(fmt::format("{}: cannot open to sync: {}", path, std::strerror(errno)));
  const bool ok = ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!ok) throw IoError(fmt::format("{}: fsync failed: {}", path, std::strerror(err)));
}

}  // namespace

std::string temporaryPath(const std::string& path) { return path + ".tmp"; }

void replaceFile(const std::string& tmp, const std::string& path, bool sync) {
  if (sync) fsyncPath(tmp, O_RDONLY);
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw IoError(fmt::format("{}: cannot rename to {}: {}", tmp, path, std::strerror(errno)));
  if (sync) {
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    fsyncPath(dir.empty() ? std::string(".") : dir.string(), O_RDONLY | O_DIRECTORY);
  }
}

void writeFileAtomically(const std::string& path, const std::string& text, bool sync) {
  const std::string tmp = temporaryPath(path);
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw IoError(fmt::format("{}: cannot write: {}", tmp, std::strerror(errno)));
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    const int err = errno;
    std::remove(tmp.c_str());  // a partial file would only take space on a full disk
    throw IoError(fmt::format("{}: write failed: {}", tmp, std::strerror(err)));
  }
  replaceFile(tmp, path, sync);
}

void createDirectories(const std::string& dir, const std::string& name, const std::string& what) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("{}: cannot create {}: {}", name, what, ec.message()));
}

}  // namespace sdpd
