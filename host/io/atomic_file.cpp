#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <mutex>
#include <regex>
#include <set>
#include <stdexcept>
#include <system_error>

#include <fmt/format.h>

namespace facet {

namespace fs = std::filesystem;

namespace {

std::mutex g_mutex;
std::set<fs::path> g_live;  // temporaries being written by this process
std::atomic<unsigned long> g_serial{0};

// The host name in the characters a file name keeps everywhere.
const std::string& host_tag() {
  static const std::string tag = [] {
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0) return std::string("host");
    std::string s;
    for (const char* p = buf; *p && s.size() < 64; ++p) s += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
    return s.empty() ? std::string("host") : s;
  }();
  return tag;
}

// Reserves a fresh temporary for `path` with O_EXCL: two writers never share one.
fs::path create_temporary(const fs::path& dir, const fs::path& path) {
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const fs::path tmp = dir / fmt::format(".{}.facet-tmp-{}-{}-{}{}", path.stem().string(), host_tag(), ::getpid(),
                                           g_serial.fetch_add(1), path.extension().string());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return tmp;
    }
    if (errno != EEXIST)
      throw std::runtime_error(fmt::format("{}: cannot create a file in folder {}: {}", path.string(), dir.string(),
                                           std::strerror(errno)));
  }
  throw std::runtime_error(fmt::format("{}: no free temporary name in folder {}", path.string(), dir.string()));
}

// Bytes an unprivileged writer may still use in `dir`'s file system, or -1 when unknown.
long long free_bytes(const fs::path& dir) {
  struct statvfs st {};
  if (::statvfs(dir.c_str(), &st) != 0) return -1;
  return static_cast<long long>(st.f_bavail) * static_cast<long long>(st.f_frsize);
}

// A writer (OpenImageIO here) reports a full disk in its own words, or not at all; errno and the
// free space left beside the partial file say it for sure.
bool looks_full(const fs::path& dir, int err) {
  constexpr long long kSlack = 1 << 20;  // less than a MiB free after a failed write: full
  const long long left = free_bytes(dir);
  return err == ENOSPC || err == EDQUOT || (left >= 0 && left < kSlack);
}

bool process_is_gone(long pid) { return pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH; }

}  // namespace

void write_atomically(const fs::path& path, const std::function<void(const fs::path& tmp)>& write) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw std::runtime_error(fmt::format("{}: folder {} does not exist", path.string(), dir.string()));
  const fs::path tmp = create_temporary(dir, path);
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_live.insert(tmp);
  }
  auto forget = [&] {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_live.erase(tmp);
  };
  errno = 0;
  try {
    write(tmp);
    fs::rename(tmp, path);
    forget();
  } catch (const std::exception& e) {
    const bool full = looks_full(dir, errno);
    std::error_code ec;
    fs::remove(tmp, ec);
    forget();
    if (full)
      throw NoSpaceError(fmt::format("{}: no space left on the device of folder {} ({} bytes free after the partial "
                                     "file was removed); nothing was written. Free space or write to another folder. "
                                     "(The writer said: {})",
                                     path.string(), dir.string(), free_bytes(dir), e.what()));
    throw;
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    forget();
    throw;
  }
}

void check_writable_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error(fmt::format("output folder {} cannot be created: {}", dir.string(),
                                         ec ? ec.message() : "a file of that name exists"));
  const fs::path tmp = create_temporary(dir, dir / "write-check.tmp");
  fs::remove(tmp, ec);
}

size_t remove_live_temporaries() {
  std::lock_guard<std::mutex> lock(g_mutex);
  size_t n = 0;
  for (const auto& p : g_live) {
    std::error_code ec;
    n += fs::remove(p, ec) ? 1 : 0;
  }
  g_live.clear();
  return n;
}

size_t remove_stale_temporaries(const fs::path& dir) {
  static const std::regex current(R"(^\..*\.facet-tmp-([A-Za-z0-9_]+)-(\d{1,9})-\d+(\.[A-Za-z0-9]+)?$)");
  static const std::regex older(R"(^\..*\.facet-tmp-(\d{1,9})(\.[A-Za-z0-9]+)?$)");
  std::error_code ec;
  size_t n = 0;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::smatch m;
    long pid = 0;
    if (std::regex_match(name, m, current)) {
      if (m[1].str() != host_tag()) continue;
      pid = std::stol(m[2].str());
    } else if (std::regex_match(name, m, older)) {
      pid = std::stol(m[1].str());
    } else {
      continue;
    }
    if (pid == ::getpid() || !process_is_gone(pid) || !it->is_regular_file(ec)) continue;
    std::error_code rm;
    n += fs::remove(it->path(), rm) ? 1 : 0;
  }
  return n;
}

}  // namespace facet
