#include "durable_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

#include "hdf5_file.h"

namespace bagnold::app {

namespace fs = std::filesystem;

namespace {

void sync_path(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::error_code ec(errno, std::generic_category());
    if (fd >= 0) ::close(fd);
    throw fs::filesystem_error("cannot force to disk", path, ec);
  }
  ::close(fd);
}

}  // namespace

fs::path temporary_path_for(const fs::path& path) { return path.string() + ".tmp"; }

void commit_durably(const fs::path& temporary, const fs::path& path) {
  sync_path(temporary, O_RDONLY);
  fs::rename(temporary, path);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  sync_path(folder, O_RDONLY | O_DIRECTORY);
}

void write_hdf5_durably(const fs::path& path, const std::function<void(Hdf5File&)>& fill) {
  const fs::path tmp = temporary_path_for(path);
  {
    Hdf5File f(tmp.string());
    fill(f);
    f.close();
  }
  commit_durably(tmp, path);
}

}  // namespace bagnold::app
