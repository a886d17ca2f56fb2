#include "core/png_file.h"

#include <libdeflate.h>

#include <cstring>
#include <fstream>
#include <memory>

#include "core/error.h"

namespace animconv {

namespace {

void putU32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xFFu));
}

// A chunk: length, type, data, and the CRC-32 of type and data (ISO/IEC 15948 §5.3).
void putChunk(std::string& out, const char type[4], const void* data, size_t size) {
  putU32(out, static_cast<uint32_t>(size));
  const size_t typeAt = out.size();
  out.append(type, 4);
  out.append(static_cast<const char*>(data), size);
  putU32(out, libdeflate_crc32(0, out.data() + typeAt, size + 4));
}

// A big-endian 32-bit number, as PNG stores its lengths and CRCs (§7.1).
uint32_t getU32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

}  // namespace

std::string encodePng(int width, int height, const std::vector<uint8_t>& rgb,
                      const std::map<std::string, std::string>& text) {
  const size_t w = static_cast<size_t>(width), h = static_cast<size_t>(height), stride = 3 * w;
  if (width <= 0 || height <= 0 || rgb.size() != stride * h)
    throw Error("a PNG needs width x height x 3 bytes of pixels");

  // The "sub" filter: each byte less the byte of the pixel to its left (§9.2, type 1).
  std::vector<uint8_t> filtered((stride + 1) * h);
  for (size_t y = 0; y < h; ++y) {
    const uint8_t* row = &rgb[y * stride];
    uint8_t* out = &filtered[y * (stride + 1)];
    out[0] = 1;
    for (size_t i = 0; i < 3 && i < stride; ++i) out[1 + i] = row[i];
    for (size_t i = 3; i < stride; ++i) out[1 + i] = static_cast<uint8_t>(row[i] - row[i - 3]);
  }
  thread_local std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(libdeflate_alloc_compressor(1));
  if (!compressor) throw Error("libdeflate: cannot make a compressor");
  std::vector<uint8_t> idat(libdeflate_zlib_compress_bound(compressor.get(), filtered.size()));
  const size_t packed = libdeflate_zlib_compress(compressor.get(), filtered.data(), filtered.size(), idat.data(), idat.size());
  if (packed == 0) throw Error("libdeflate: the frame did not fit its compression bound");

  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  putU32(header, static_cast<uint32_t>(width));
  putU32(header, static_cast<uint32_t>(height));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, truecolour, deflate, filtered rows, no interlace
  putChunk(png, "IHDR", header.data(), header.size());
  const char intent = 0;  // perceptual; the pixels are sRGB (§11.3.3.5), with gAMA as §11.3.3.5 asks
  putChunk(png, "sRGB", &intent, 1);
  std::string gamma;
  putU32(gamma, 45455);
  putChunk(png, "gAMA", gamma.data(), gamma.size());
  for (const auto& [key, value] : text) {
    if (key.empty() || key.size() > 79) throw Error("a PNG text key must have 1 to 79 characters: '" + key + "'");
    std::string chunk = key;
    chunk.push_back('\0');
    chunk += value;
    putChunk(png, "tEXt", chunk.data(), chunk.size());
  }
  putChunk(png, "IDAT", idat.data(), packed);
  putChunk(png, "IEND", nullptr, 0);
  return png;
}

std::optional<std::map<std::string, std::string>> readPngText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char signature[8];
  if (!in.read(signature, 8) || std::memcmp(signature, "\x89PNG\r\n\x1a\n", 8) != 0) return std::nullopt;
  std::map<std::string, std::string> text;
  constexpr uint32_t kLongestText = 1u << 20;  // a longer chunk before the image is not ours
  std::string chunk;
  for (;;) {
    unsigned char head[8];
    if (!in.read(reinterpret_cast<char*>(head), 8)) return std::map<std::string, std::string>{};
    const uint32_t length = getU32(head);
    const std::string type(reinterpret_cast<const char*>(head) + 4, 4);
    if (type == "IDAT" || type == "IEND") return text;
    if (length > kLongestText) return std::map<std::string, std::string>{};
    chunk.assign(type);
    chunk.resize(4 + length + 4);
    if (!in.read(chunk.data() + 4, static_cast<std::streamsize>(length + 4))) return std::map<std::string, std::string>{};
    const uint32_t stored = getU32(reinterpret_cast<const unsigned char*>(chunk.data() + 4 + length));
    if (libdeflate_crc32(0, chunk.data(), 4 + length) != stored) return std::map<std::string, std::string>{};
    if (type != "tEXt") continue;
    const std::string data = chunk.substr(4, length);
    const size_t zero = data.find('\0');
    if (zero != std::string::npos) text[data.substr(0, zero)] = data.substr(zero + 1);
  }
}

}  // namespace animconv
