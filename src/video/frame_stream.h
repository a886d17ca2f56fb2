#pragma once
// Frames handed from `animconv run` to its mux child through a pipe, in frame order, as the
// renderer finishes them: the mux encodes while the render goes on, and a rendered frame is
// never decoded again from its PNG. A frame already on disk (a resumed run) is only named;
// the mux reads its PNG itself. Each record is a header — the frame number, its size, and
// whether pixels follow — then width * height * 3 bytes of 8-bit sRGB, rows from the top.
#include <cstdint>
#include <vector>

namespace animconv::video {

struct StreamedFrame {
  int64_t frame = -1;
  bool onDisk = false;           // no pixels follow: frames/NNNNN.png holds them
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;      // width * height * 3 unless onDisk
};

// Writes one record to `fd`; `rgb` null names a frame on disk. Throws Error when the reader
// has gone (EPIPE: the mux stopped).
void writeStreamedFrame(int fd, int64_t frame, const uint8_t* rgb, int width, int height);

// Reads the next record into `out` (reusing its buffer); false at the end of the stream.
// Throws InputError on a malformed record.
bool readStreamedFrame(int fd, StreamedFrame& out);

}  // namespace animconv::video
