#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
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

// A reserved temporary, known to remove_live_temporaries while it exists; removed on
// destruction unless it was put in place (keep()).
class Temporary {
 public:
  Temporary(const fs::path& dir, const fs::path& target) : path_(create_temporary(dir, target)) {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_live.insert(path_);
  }
  ~Temporary() {
    if (!kept_) {
      std::error_code ec;
      fs::remove(path_, ec);
    }
    std::lock_guard<std::mutex> lock(g_mutex);
    g_live.erase(path_);
  }
  Temporary(const Temporary&) = delete;
  Temporary& operator=(const Temporary&) = delete;
  const fs::path& path() const { return path_; }
  void keep() { kept_ = true; }

 private:
  fs::path path_;
  bool kept_ = false;
};

fs::path folder_of(const fs::path& file) { return file.has_parent_path() ? file.parent_path() : fs::path("."); }

// Runs write(); a failure on a full device becomes NoSpaceError naming `path` and `dir`.
void on_device(const fs::path& path, const fs::path& dir, const std::function<void()>& write) {
  errno = 0;
  try {
    write();
  } catch (const NoSpaceError&) {
    throw;
  } catch (const std::exception& e) {
    if (looks_full(dir, errno))
      throw NoSpaceError(fmt::format("{}: no space left on the device of folder {} ({} bytes free after the partial "
                                     "file was removed); nothing was written. Free space or write to another folder. "
                                     "(The writer said: {})",
                                     path.string(), dir.string(), free_bytes(dir), e.what()));
    throw;
  }
}

// The finished temporary `from`, written through to a character device, a FIFO or standard output.
void copy_to_stream(const fs::path& from, const OutputTarget& t) {
  const bool stdout_ = t.path == "-";
  if (stdout_) std::cout.flush();
  const int fd = stdout_ ? STDOUT_FILENO : ::open(t.file.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0)
    throw std::runtime_error(fmt::format("{}: cannot open for writing: {}", t.path.string(), std::strerror(errno)));
  std::ifstream in(from, std::ios::binary);
  std::vector<char> buf(1 << 16);
  std::string failed;
  while (failed.empty() && in) {
    in.read(buf.data(), std::streamsize(buf.size()));
    for (std::streamsize done = 0, n = in.gcount(); done < n;) {
      const ssize_t w = ::write(fd, buf.data() + done, size_t(n - done));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        failed = std::strerror(errno);
        break;
      }
      done += w;
    }
  }
  if (!stdout_) ::close(fd);
  if (failed.empty() && in.bad()) failed = "the temporary could not be read back";
  if (!failed.empty()) throw std::runtime_error(fmt::format("{}: writing failed: {}", t.path.string(), failed));
}

const char* kind_of(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a folder; name a file in it";
    case fs::file_type::block: return "a block device";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

}  // namespace

OutputTarget resolve_output(const fs::path& path) {
  OutputTarget t{path, path, false};
  if (path == "-") {
    t.stream = true;
    return t;
  }
  for (int hop = 0;; ++hop) {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(t.file, ec);
    if (st.type() == fs::file_type::symlink) {
      if (hop == 40) throw std::runtime_error(fmt::format("{}: too many levels of symbolic links", path.string()));
      const fs::path to = fs::read_symlink(t.file, ec);
      if (ec) throw std::runtime_error(fmt::format("{}: cannot read the link: {}", path.string(), ec.message()));
      t.file = to.is_absolute() ? to : folder_of(t.file) / to;
      continue;
    }
    if (st.type() == fs::file_type::character || st.type() == fs::file_type::fifo) {
      t.stream = true;
      return t;
    }
    if (st.type() != fs::file_type::not_found && st.type() != fs::file_type::regular)
      throw std::runtime_error(fmt::format("{}: is {}; facet writes files, character devices, FIFOs and standard "
                                           "output (-)",
                                           path.string(), kind_of(st.type())));
    break;
  }
  const fs::path dir = folder_of(t.file);
  if (!fs::is_directory(dir))
    throw std::runtime_error(fmt::format("{}: folder {} does not exist", path.string(), dir.string()));
  return t;
}

void write_atomically(const fs::path& path, const std::function<void(const fs::path& tmp)>& write) {
  const OutputTarget t = resolve_output(path);
  if (t.stream) {
    const fs::path dir = fs::temp_directory_path();
    Temporary tmp(dir, t.file);
    on_device(path, dir, [&] { write(tmp.path()); });
    copy_to_stream(tmp.path(), t);
    return;
  }
  const fs::path dir = folder_of(t.file);
  Temporary tmp(dir, t.file);
  on_device(path, dir, [&] { write(tmp.path()); });
  std::error_code ec;
  const fs::file_status old = fs::status(t.file, ec);
  if (!ec && fs::is_regular_file(old)) fs::permissions(tmp.path(), old.permissions(), ec);  // keep its mode
  fs::rename(tmp.path(), t.file);
  tmp.keep();
}

void write_text_to(const fs::path& file, const std::string& text, const fs::path& named) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(fmt::format("{}: writing failed", named.string()));
}

void write_text_atomically(const fs::path& path, const std::string& text) {
  write_atomically(path, [&](const fs::path& tmp) { write_text_to(tmp, text, path); });
}

void write_together(const std::vector<fs::path>& paths,
                    const std::function<void(const std::vector<fs::path>& tmps)>& write) {
  std::vector<OutputTarget> targets;
  for (const fs::path& p : paths) {
    targets.push_back(resolve_output(p));
    if (targets.back().stream)
      throw std::runtime_error(fmt::format("{}: is one of {} outputs that are written together; name a file",
                                           p.string(), paths.size()));
  }
  std::vector<std::unique_ptr<Temporary>> tmps;
  std::vector<fs::path> names;
  for (const OutputTarget& t : targets) {
    tmps.push_back(std::make_unique<Temporary>(folder_of(t.file), t.file));
    names.push_back(tmps.back()->path());
  }
  on_device(paths.front(), folder_of(targets.front().file), [&] { write(names); });
  // Put in place: each replaced file is kept under a second name (a hard link) until all are in.
  std::vector<std::unique_ptr<Temporary>> olds(targets.size());
  for (size_t i = 0; i < targets.size(); ++i) {
    std::error_code ec;
    if (!fs::is_regular_file(targets[i].file, ec)) continue;
    olds[i] = std::make_unique<Temporary>(folder_of(targets[i].file), targets[i].file);
    fs::remove(olds[i]->path(), ec);
    fs::create_hard_link(targets[i].file, olds[i]->path(), ec);
    if (ec) fs::copy_file(targets[i].file, olds[i]->path(), fs::copy_options::overwrite_existing);
  }
  size_t placed = 0;
  try {
    for (; placed < targets.size(); ++placed) fs::rename(tmps[placed]->path(), targets[placed].file);
  } catch (...) {
    for (size_t j = 0; j < placed; ++j) {
      std::error_code ec;
      if (olds[j]) {
        fs::rename(olds[j]->path(), targets[j].file, ec);
        if (!ec) olds[j]->keep();
      } else {
        fs::remove(targets[j].file, ec);
      }
    }
    throw;
  }
  for (auto& t : tmps) t->keep();
}

void refuse_inputs_as_outputs(const std::vector<fs::path>& outputs, const std::vector<JobInput>& inputs) {
  for (const fs::path& out : outputs) {
    if (out == "-") continue;
    for (const auto& [in, what] : inputs) {
      std::error_code ec;
      if (fs::equivalent(out, in, ec) && !ec)
        throw std::runtime_error(fmt::format("{}: is {} of this job ({}); name another output", out.string(), what,
                                             in.string()));
    }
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
