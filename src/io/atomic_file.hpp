// Files appear under their final name only when complete: written beside it, flushed to disk
// (fsync), then renamed (atomic within one file system). Every write is checked; a failure
// removes the temporary file and throws a WriteError naming the file and the cause ("disk full
// writing X").
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <string_view>
#include <utility>

namespace pdp {

struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The message for a failed write of `file` with errno `err`.
[[noreturn]] void throw_write_error(const std::filesystem::path& file, int err);

// Writes `content` to `file` atomically.
void write_file_atomic(const std::filesystem::path& file, std::string_view content);
// Calls write(temp) to produce the file under a temporary name, then syncs and renames it to
// `file`; write must throw (or leave no file) on failure.
void write_atomic_with(const std::filesystem::path& file,
                       const std::function<void(const std::filesystem::path&)>& write);

// A file grown by appending whole records (response.csv): each append is one write(2), so a
// crash leaves at most one incomplete last line; sync() makes what was appended durable.
class AppendFile {
 public:
  explicit AppendFile(std::filesystem::path file);  // opens for appending (must exist)
  ~AppendFile();
  AppendFile(AppendFile&& o) noexcept : file_(std::move(o.file_)), fd_(std::exchange(o.fd_, -1)) {}
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  void append(std::string_view text);
  void sync();

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

// A checked output buffer on a file descriptor, with a running CRC-32 of what went through it
// since reset_crc(): the checkpoint writer streams gigabytes through it without a copy.
class FdOutBuf : public std::streambuf {
 public:
  // Creates or truncates `file`; errors name `shown` (the final name of a temporary file).
  FdOutBuf(const std::filesystem::path& file, const std::filesystem::path& shown);
  ~FdOutBuf() override;
  FdOutBuf(const FdOutBuf&) = delete;
  FdOutBuf& operator=(const FdOutBuf&) = delete;
  // Starts the CRC-32 and byte count afresh at the current position.
  void begin_checksum() {
    flush_buffer();
    crc_ = 0;
    bytes_ = 0;
  }
  std::uint32_t checksum() {
    flush_buffer();
    return crc_;
  }
  std::uint64_t checksummed_bytes() {
    flush_buffer();
    return bytes_;
  }
  // Flushes, fsyncs and closes; throws WriteError on any failure so far.
  void close();

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  void flush_buffer();
  void write_all(const char* s, std::size_t n);
  std::filesystem::path file_;
  int fd_ = -1;
  std::uint32_t crc_ = 0;
  std::uint64_t bytes_ = 0;
  char buf_[1 << 16];
};

// The CRC-32 (zlib) of `n` bytes continuing `crc`.
std::uint32_t crc32_update(std::uint32_t crc, const void* data, std::size_t n);

}  // namespace pdp
