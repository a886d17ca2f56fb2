#include "core/png_file.h"

#include <libdeflate.h>

#include <cstdlib>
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

namespace {

struct DecompressorDeleter {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

// The Paeth predictor (§9.4): the neighbour, left, above or upper left, nearest to
// left + above - upper left.
uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<uint8_t>(a);
  return static_cast<uint8_t>(pb <= pc ? b : c);
}

// Row `y` of `filtered` (its filter type byte, then `stride` bytes) undone into `out`, given
// the row above it (null for the first): §9.2, 3 bytes a pixel.
bool unfilterRow(const uint8_t* filtered, const uint8_t* above, uint8_t* out, size_t stride) {
  constexpr size_t bpp = 3;
  const uint8_t type = filtered[0];
  const uint8_t* in = filtered + 1;
  for (size_t i = 0; i < stride; ++i) {
    const int a = i >= bpp ? out[i - bpp] : 0, b = above ? above[i] : 0, c = above && i >= bpp ? above[i - bpp] : 0;
    int predictor = 0;
    switch (type) {
      case 0: predictor = 0; break;
      case 1: predictor = a; break;
      case 2: predictor = b; break;
      case 3: predictor = (a + b) / 2; break;
      case 4: predictor = paeth(a, b, c); break;
      default: return false;
    }
    out[i] = static_cast<uint8_t>(in[i] + predictor);
  }
  return true;
}

}  // namespace

bool readPngRgb8(const std::filesystem::path& path, int& width, int& height, std::vector<uint8_t>& rgb,
                 PngReadBuffers& buffers) {
  std::string& file = buffers.file;
  std::vector<uint8_t>& idat = buffers.idat;
  std::vector<uint8_t>& filtered = buffers.filtered;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return false;
  file.resize(static_cast<size_t>(in.tellg()));
  in.seekg(0);
  if (!in.read(file.data(), static_cast<std::streamsize>(file.size()))) return false;
  const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
  if (file.size() < 8 || std::memcmp(bytes, "\x89PNG\r\n\x1a\n", 8) != 0) return false;
  size_t at = 8;
  bool header = false;
  idat.clear();
  for (;;) {
    if (at + 12 > file.size()) return false;  // cut short before IEND
    const uint32_t length = getU32(bytes + at);
    if (length > file.size() - at - 12) return false;
    const unsigned char* type = bytes + at + 4;
    const unsigned char* data = type + 4;
    if (libdeflate_crc32(0, type, length + 4) != getU32(data + length)) return false;
    at += 12 + length;
    if (std::memcmp(type, "IHDR", 4) == 0) {
      // 8 bits, truecolour, deflate, the standard filters, no interlace.
      if (length != 13 || std::memcmp(data + 8, "\x08\x02\x00\x00\x00", 5) != 0) return false;
      width = static_cast<int>(getU32(data)), height = static_cast<int>(getU32(data + 4));
      if (width <= 0 || height <= 0 || width > (1 << 16) || height > (1 << 16)) return false;
      header = true;
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      if (!header) return false;
      idat.insert(idat.end(), data, data + length);
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      break;
    } else if (std::memcmp(type, "PLTE", 4) == 0 || !(type[0] & 0x20)) {
      return false;  // a palette, or a critical chunk this reader does not know
    }
  }
  if (!header || idat.empty()) return false;
  const size_t stride = 3 * static_cast<size_t>(width), rows = static_cast<size_t>(height);
  // Deflate packs at most 1032 bytes into one: a header that claims more pixels than the
  // data could hold is refused before its buffer is made.
  if ((stride + 1) * rows > idat.size() * 1032 + 1032) return false;
  filtered.resize((stride + 1) * rows);
  thread_local std::unique_ptr<libdeflate_decompressor, DecompressorDeleter> decompressor(
      libdeflate_alloc_decompressor());
  if (!decompressor) return false;
  size_t out = 0;
  if (libdeflate_zlib_decompress(decompressor.get(), idat.data(), idat.size(), filtered.data(), filtered.size(),
                                 &out) != LIBDEFLATE_SUCCESS ||
      out != filtered.size())
    return false;
  rgb.resize(stride * rows);
  for (size_t y = 0; y < rows; ++y)
    if (!unfilterRow(&filtered[y * (stride + 1)], y > 0 ? &rgb[(y - 1) * stride] : nullptr, &rgb[y * stride], stride))
      return false;
  return true;
}

}  // namespace animconv
