#include "report/output_files.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <random>
#include <streambuf>

#include "error.h"
#include "stop.h"

namespace guardspeed {

namespace {

namespace fs = std::filesystem;

// Named temporary files not yet renamed, for the signal handlers: fixed slots, no allocation.
constexpr int kSlots = 64;
constexpr std::size_t kNameBytes = 4096;
char g_names[kSlots][kNameBytes];
std::atomic<bool> g_used[kSlots];

int register_name(const std::string& name) {
  if (name.size() >= kNameBytes) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_used[i].load() || !g_used[i].compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_names[i], name.c_str(), name.size() + 1);
    return i;
  }
  return -1;
}

void unregister_name(int slot) {
  if (slot >= 0) g_used[slot] = false;
}

std::string errno_text(int e) { return std::strerror(e); }

/// A streambuf on a file descriptor that remembers the first failed write; checks the time limit
/// once per buffer, so that writing a huge report stops too.
class FdBuf : public std::streambuf {
 public:
  explicit FdBuf(int fd) : fd_(fd), buffer_(1 << 16) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    check_stop();
    const char* p = pbase();
    while (p < pptr() && !error_) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) error_ = n < 0 ? errno : EIO;
      else p += n;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return !error_;
  }
  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};

std::string folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::string random_suffix() {
  static std::mt19937_64 rng(std::random_device{}() ^ static_cast<unsigned long long>(::getpid()));
  static const char* digits = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string s;
  for (int i = 0; i < 10; ++i) s += digits[rng() % 36];
  return s;
}

mode_t current_umask() {
  static const mode_t mask = [] {
    const mode_t m = ::umask(0);
    ::umask(m);
    return m;
  }();
  return mask;
}

}  // namespace

struct OutputFiles::Output {
  std::string option, path;  // as given
  std::string target;        // the file renamed over (symbolic links followed)
  int fd = -1;
  std::string named;  // the named temporary file (fallback), or empty with O_TMPFILE
  int slot = -1;
  bool written = false, committed = false;

  ~Output() { drop(); }
  void drop() {
    if (fd >= 0) ::close(fd), fd = -1;
    if (!named.empty() && !committed) ::unlink(named.c_str());
    unregister_name(slot), slot = -1;
    named.clear();
  }
};

OutputFiles::OutputFiles() = default;
OutputFiles::~OutputFiles() { discard(); }

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  const bool xa = fs::exists(a, ea), xb = fs::exists(b, eb);
  if (xa && xb) {
    std::error_code e;
    return fs::equivalent(a, b, e);
  }
  return fs::weakly_canonical(a, ea) == fs::weakly_canonical(b, eb);
}

bool OutputFiles::has(const std::string& path) const {
  for (const auto& o : outputs_)
    if (o->path == path) return true;
  return false;
}

void OutputFiles::add(const std::string& option, const std::string& path, const std::vector<InputFile>& inputs) {
  if (path.empty()) return;
  if (path.find('\0') != std::string::npos) throw Error(option + ": a path with a NUL character");
  if (path == "-") {
    if (stdout_taken_) throw Error("only one output can be '-' (stdout)");
    stdout_taken_ = true;
    return;
  }
  for (const auto& o : outputs_)
    if (same_file(o->path, path)) throw Error(path + ": given for both " + o->option + " and " + option);
  for (const InputFile& in : inputs)
    if (!in.path.empty() && in.path != "-" && same_file(in.path, path))
      throw Error(path + ": " + option + " would overwrite " + in.what + " being read");
  auto out = std::make_unique<Output>();
  out->option = option;
  out->path = path;
  out->target = path;
  struct stat st {};
  mode_t mode = 0666 & ~current_umask();
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw Error(path + ": " + option + " names a folder, not a file");
    if (!S_ISREG(st.st_mode))
      throw Error(path + ": " + option + " names a " +
                  (S_ISFIFO(st.st_mode) ? "FIFO" : S_ISSOCK(st.st_mode) ? "socket" : "device") +
                  ", not a regular file (use '-' and a pipe for streams)");
    if (::access(path.c_str(), W_OK) != 0)
      throw Error(path + ": cannot write " + option + ": " + errno_text(errno));
    std::error_code ec;
    const fs::path real = fs::canonical(path, ec);  // write where a symbolic link points
    if (!ec) out->target = real.string();
    mode = st.st_mode & 07777;
  } else if (errno != ENOENT && errno != ENOTDIR) {
    throw Error(path + ": cannot write " + option + ": " + errno_text(errno));
  }
  const std::string folder = folder_of(out->target);
  struct stat dst {};
  if (::stat(folder.c_str(), &dst) != 0)
    throw Error(path + ": cannot write " + option + ": folder '" + folder + "' " +
                (errno == ENOENT ? "does not exist" : errno_text(errno)));
  if (!S_ISDIR(dst.st_mode)) throw Error(path + ": cannot write " + option + ": '" + folder + "' is not a folder");
#ifdef O_TMPFILE
  out->fd = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, mode);
  if (out->fd < 0 && errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL && errno != ENOENT)
    throw Error(path + ": cannot write " + option + " in folder '" + folder + "': " + errno_text(errno));
#endif
  if (out->fd < 0) {  // no O_TMPFILE here: a hidden named file, removed on any failure or signal
    const std::string base = fs::path(out->target).filename().string();
    for (int attempt = 0; attempt < 16 && out->fd < 0; ++attempt) {
      const std::string name = (fs::path(folder) / ("." + base + "." + random_suffix() + ".tmp")).string();
      out->slot = register_name(name);
      out->fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
      if (out->fd >= 0) {
        out->named = name;
        break;
      }
      unregister_name(out->slot), out->slot = -1;
      if (errno != EEXIST)
        throw Error(path + ": cannot write " + option + " in folder '" + folder + "': " + errno_text(errno));
    }
    if (out->fd < 0) throw Error(path + ": cannot create a temporary file in folder '" + folder + "'");
  }
  (void)::fchmod(out->fd, mode);
  outputs_.push_back(std::move(out));
}

void OutputFiles::write(const std::string& path, const std::function<void(std::ostream&)>& writer) {
  if (path == "-") {
    writer(std::cout);
    std::cout.flush();
    if (!std::cout) throw Error("<stdout>: write failed");
    return;
  }
  Output* out = nullptr;
  for (const auto& o : outputs_)
    if (o->path == path) out = o.get();
  if (!out || out->fd < 0) throw Error(path + ": internal error: output not opened before the run");
  FdBuf buf(out->fd);
  std::ostream stream(&buf);
  writer(stream);
  stream.flush();
  int error = buf.error();
  if (!error && !stream) error = EIO;
  if (!error && ::fsync(out->fd) != 0 && errno != EINVAL && errno != EROFS) error = errno;
  if (error) {
    const std::string option = out->option;
    discard();
    throw Error(path + ": cannot write " + option + ": " + errno_text(error) +
                "; no output of this run was written, old files are unchanged");
  }
  out->written = true;
}

void OutputFiles::commit(std::atomic<bool>* done_flag) {
  const std::lock_guard<std::mutex> lock(output_commit_mutex());
  // First give every anonymous file a hidden name in its folder (all or none), then rename.
  for (const auto& o : outputs_) {
    if (!o->written) throw Error(o->path + ": internal error: output not written");
    if (!o->named.empty()) continue;
    const std::string folder = folder_of(o->target);
    const std::string proc = "/proc/self/fd/" + std::to_string(o->fd);
    for (int attempt = 0; attempt < 16; ++attempt) {
      const std::string name =
          (fs::path(folder) / ("." + fs::path(o->target).filename().string() + "." + random_suffix() + ".tmp")).string();
      o->slot = register_name(name);
      if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
        o->named = name;
        break;
      }
      const int e = errno;
      unregister_name(o->slot), o->slot = -1;
      if (e != EEXIST) {
        const std::string what = o->path + ": cannot write " + o->option + ": " + errno_text(e);
        discard();
        throw Error(what + "; no output of this run was written, old files are unchanged");
      }
    }
    if (o->named.empty()) {
      const std::string what = o->path;
      discard();
      throw Error(what + ": cannot name the temporary file; no output of this run was written");
    }
  }
  std::string done;
  for (const auto& o : outputs_) {
    if (::rename(o->named.c_str(), o->target.c_str()) != 0) {
      const std::string what = o->path + ": cannot replace the file: " + errno_text(errno);
      discard();
      throw Error(what +
                  (done.empty() ? "; no output of this run was written" : "; written: " + done + "; the others are unchanged"));
    }
    o->committed = true;
    unregister_name(o->slot), o->slot = -1;
    done += (done.empty() ? "" : ", ") + o->path;
  }
  for (const auto& o : outputs_) o->named.clear(), o->drop();
  outputs_.clear();
  if (done_flag) *done_flag = true;
}

void OutputFiles::discard() {
  for (const auto& o : outputs_) o->drop();
  outputs_.clear();
}

std::mutex& output_commit_mutex() {
  static std::mutex m;
  return m;
}

void remove_pending_output_files() {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i].load()) ::unlink(g_names[i]);
}

namespace {
void on_fatal_signal(int sig) {
  remove_pending_output_files();
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}
}  // namespace

void install_output_signal_handlers() {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction sa {};
    sa.sa_handler = on_fatal_signal;
    sigemptyset(&sa.sa_mask);
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace guardspeed
