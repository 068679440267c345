#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>
#include <zlib.h>

namespace pdp {

namespace fs = std::filesystem;

void throw_write_error(const fs::path& file, int err) {
  if (err == ENOSPC || err == EDQUOT) throw WriteError("disk full writing " + file.string());
  if (err == EFBIG)
    throw WriteError("file size limit reached writing " + file.string() + " (ulimit -f)");
  throw WriteError("could not write " + file.string() + ": " + std::strerror(err));
}

namespace {

void write_fd(int fd, const fs::path& file, const char* s, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, s, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw_write_error(file, errno);
    }
    s += w;
    n -= std::size_t(w);
  }
}

// fsync of the file `path`; errors name `shown`.
void fsync_path(const fs::path& path, const fs::path& shown) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw_write_error(shown, errno);
  const int rc = ::fsync(fd), err = errno;
  ::close(fd);
  if (rc != 0) throw_write_error(shown, err);
}

fs::path temp_name(const fs::path& file) {
  auto temp = file;
  temp += ".part" + std::to_string(::getpid());
  return temp;
}

}  // namespace

void write_atomic_with(const fs::path& file, const std::function<void(const fs::path&)>& write) {
  const fs::path temp = temp_name(file);
  try {
    write(temp);
    if (!fs::exists(temp)) throw WriteError("could not write " + file.string());
    fsync_path(temp, file);
    std::error_code ec;
    fs::rename(temp, file, ec);
    if (ec) throw_write_error(file, ec.value());
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
  // The folder is not synced after the rename: a rename lost in a power cut leaves the file's
  // previous version, complete too, and syncing the folder would double the cost of a frame.
}

void write_file_atomic(const fs::path& file, std::string_view content) {
  write_atomic_with(file, [&](const fs::path& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw_write_error(file, errno);
    try {
      write_fd(fd, file, content.data(), content.size());
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) throw_write_error(file, errno);
  });
}

AppendFile::AppendFile(fs::path file) : file_(std::move(file)) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (fd_ < 0) throw_write_error(file_, errno);
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::append(std::string_view text) { write_fd(fd_, file_, text.data(), text.size()); }

void AppendFile::sync() {
  if (::fsync(fd_) != 0) throw_write_error(file_, errno);
}

FdOutBuf::FdOutBuf(const fs::path& file, const fs::path& shown) : file_(shown) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw_write_error(shown, errno);
  setp(buf_, buf_ + sizeof buf_);
}

FdOutBuf::~FdOutBuf() {
  if (fd_ >= 0) ::close(fd_);
}

void FdOutBuf::write_all(const char* s, std::size_t n) {
  crc_ = crc32_update(crc_, s, n);
  bytes_ += n;
  write_fd(fd_, file_, s, n);
}

void FdOutBuf::flush_buffer() {
  if (pptr() > pbase()) write_all(pbase(), std::size_t(pptr() - pbase()));
  setp(buf_, buf_ + sizeof buf_);
}

// A failed write throws WriteError out of these; std::ostream passes it on only with
// exceptions(badbit) set (else it swallows it into badbit), so the checkpoint writer sets that.
FdOutBuf::int_type FdOutBuf::overflow(int_type c) {
  flush_buffer();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize FdOutBuf::xsputn(const char* s, std::streamsize n) {
  if (n < std::streamsize(sizeof buf_)) return std::streambuf::xsputn(s, n);
  flush_buffer();
  write_all(s, std::size_t(n));  // large arrays go straight to the file
  return n;
}

int FdOutBuf::sync() {
  flush_buffer();
  return 0;
}

void FdOutBuf::close() {
  flush_buffer();
  if (::fsync(fd_) != 0) throw_write_error(file_, errno);
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) throw_write_error(file_, errno);
}

std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n) {
  const auto* p = static_cast<const Bytef*>(data);
  while (n > 0) {  // zlib takes uInt lengths
    const uInt chunk = uInt(std::min<std::size_t>(n, 1u << 30));
    crc = std::uint32_t(::crc32(crc, p, chunk));
    p += chunk;
    n -= chunk;
  }
  return crc;
}

}  // namespace pdp
