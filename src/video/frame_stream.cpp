#include "video/frame_stream.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/core.h>

#include "core/error.h"

namespace animconv::video {

namespace {

constexpr uint32_t kMagic = 0x52464341;  // "ACFR"

struct Header {
  uint32_t magic = kMagic;
  uint32_t onDisk = 0;
  int64_t frame = 0;
  int32_t width = 0, height = 0;
};

void writeAll(int fd, const void* data, size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(std::string("handing a frame to the mux: ") + std::strerror(errno));
    p += n, size -= static_cast<size_t>(n);
  }
}

// False when the stream ends before the first byte; an end inside the record is an error.
bool readAll(int fd, void* data, size_t size) {
  auto* p = static_cast<char*>(data);
  size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(fd, p + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(std::string("reading a frame from the run: ") + std::strerror(errno));
    if (n == 0) {
      if (got == 0) return false;
      throw InputError("the frame stream ended inside a frame");
    }
    got += static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

void writeStreamedFrame(int fd, int64_t frame, const uint8_t* rgb, int width, int height) {
  Header h;
  h.onDisk = rgb ? 0 : 1;
  h.frame = frame, h.width = width, h.height = height;
  writeAll(fd, &h, sizeof h);
  if (rgb) writeAll(fd, rgb, static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
}

bool readStreamedFrame(int fd, StreamedFrame& out) {
  Header h;
  if (!readAll(fd, &h, sizeof h)) return false;
  if (h.magic != kMagic || h.width < 0 || h.height < 0 || h.width > 16384 || h.height > 16384)
    throw InputError("the frame stream holds something other than frames");
  out.frame = h.frame;
  out.onDisk = h.onDisk != 0;
  out.width = h.width, out.height = h.height;
  if (out.onDisk) return true;
  out.rgb.resize(static_cast<size_t>(h.width) * static_cast<size_t>(h.height) * 3);
  if (!readAll(fd, out.rgb.data(), out.rgb.size())) throw InputError("the frame stream ended inside a frame");
  return true;
}

}  // namespace animconv::video
