// File: runtime/src/image_io.cpp
// Purpose: Radiance .hdr (stb_image, after our own header + RLE validation), OpenEXR (OpenEXR 3 from an
// in-memory stream, after our own dataWindow check) and PFM readers into cgaprt::Image (image.hpp).
#include "cgaprt/io/image.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <sys/stat.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfThreading.h>

// stb_image: the only translation unit that instantiates it; everything but the HDR decoder is
// compiled out (cgaprt reads no LDR formats), and stdio is not used (we hand it memory).
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_HDR
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#include <stb_image.h>

#include "cgaprt/rotation/parallel.hpp"

namespace cgaprt {
namespace {

using Bytes = std::vector<unsigned char>;

// Header text quoted in a message may hold any byte; Python decodes messages as UTF-8, so bytes
// outside printable ASCII are written as \xNN.
std::string printable(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f) {
      out.push_back(char(c));
    } else {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  return out;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + printable(what));
}

Bytes read_all(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) fail(path, std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) fail(path, "is a directory, not an image file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  Bytes data;
  if (S_ISREG(st.st_mode)) data.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) data.insert(data.end(), buf, buf + in.gcount());
  if (in.bad()) fail(path, "read error");
  return data;
}

void check_size(const std::string& path, std::uint64_t width, std::uint64_t height, const ImageReadOptions& o) {
  if (width == 0 || height == 0)
    fail(path, "header gives an empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  if (width > o.max_dimension || height > o.max_dimension || width * height > o.max_texels)
    fail(path, "header claims an absurd size " + std::to_string(width) + "x" + std::to_string(height) +
                   " (limits: " + std::to_string(o.max_dimension) + " per side, " + std::to_string(o.max_texels) +
                   " texels); refusing to allocate");
}

// NaN/Inf policy shared by all formats (image.hpp).
void check_finite(const std::string& path, Image& img, const ImageReadOptions& o) {
  const std::size_t n = img.width * img.height;
  for (std::size_t t = 0; t < n; ++t) {
    float* p = &img.rgb[3 * t];
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
    if (!o.sanitize_nonfinite)
      fail(path, "texel (row " + std::to_string(t / img.width) + ", column " + std::to_string(t % img.width) +
                     ") is not finite (NaN or Inf); pass sanitize=True to replace non-finite values by 0");
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(p[c])) p[c] = 0.0f;
    ++img.sanitized;
  }
}

// ---------------------------------------------------------------------------------------------- PFM

Image decode_pfm(const std::string& path, const Bytes& d, const ImageReadOptions& o) {
  std::size_t pos = 0;
  auto is_space = [](unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  auto token = [&](const char* what) {
    while (pos < d.size() && is_space(d[pos])) ++pos;
    const std::size_t begin = pos;
    while (pos < d.size() && !is_space(d[pos]) && pos - begin < 64) ++pos;
    if (begin == pos) fail(path, std::string("PFM header truncated (no ") + what + ")");
    if (pos - begin >= 64) fail(path, std::string("PFM header: ") + what + " field is too long (corrupt header)");
    return std::string(d.begin() + std::ptrdiff_t(begin), d.begin() + std::ptrdiff_t(pos));
  };
  const std::string magic = token("magic");
  if (magic != "PF" && magic != "Pf") fail(path, "not a PFM file (magic '" + magic + "', expected PF or Pf)");
  const int channels = magic == "PF" ? 3 : 1;
  auto parse_uint = [&](const std::string& s, const char* what) {
    if (s.empty() || s.size() > 12 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      fail(path, std::string("PFM header: ") + what + " '" + s + "' is not a positive integer");
    return std::stoull(s);
  };
  const std::uint64_t width = parse_uint(token("width"), "width");
  const std::uint64_t height = parse_uint(token("height"), "height");
  const std::string scale_text = token("scale");
  char* end = nullptr;
  const double scale = std::strtod(scale_text.c_str(), &end);
  if (end != scale_text.c_str() + scale_text.size() || !std::isfinite(scale) || scale == 0.0)
    fail(path, "PFM header: scale '" + scale_text + "' is not a non-zero number");
  if (pos >= d.size() || !is_space(d[pos])) fail(path, "PFM header truncated (no whitespace after the scale)");
  ++pos;  // exactly one whitespace character separates the header from the raster
  check_size(path, width, height, o);
  const std::uint64_t need = width * height * std::uint64_t(channels) * 4;
  if (d.size() - pos < need)
    fail(path, "truncated PFM raster: " + std::to_string(d.size() - pos) + " bytes after the header, " +
                   std::to_string(need) + " needed for " + std::to_string(width) + "x" + std::to_string(height) +
                   (channels == 3 ? " RGB" : " grey"));
  const bool little = scale < 0.0;
  const std::uint16_t probe = 1;
  const bool host_little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
  Image img;
  img.width = width;
  img.height = height;
  img.rgb.resize(width * height * 3);
  for (std::uint64_t r = 0; r < height; ++r) {
    const unsigned char* src = d.data() + pos + (r * width * channels) * 4;
    float* dst = &img.rgb[(height - 1 - r) * width * 3];  // PFM stores the bottom row first
    for (std::uint64_t i = 0; i < width * std::uint64_t(channels); ++i) {
      unsigned char b[4];
      std::memcpy(b, src + 4 * i, 4);
      if (little != host_little) std::swap(b[0], b[3]), std::swap(b[1], b[2]);
      float v;
      std::memcpy(&v, b, 4);
      if (channels == 3) dst[i] = v;
      else dst[3 * i] = dst[3 * i + 1] = dst[3 * i + 2] = v;
    }
  }
  check_finite(path, img, o);
  return img;
}

// ---------------------------------------------------------------------------------------------- HDR

// Walks the same header and scanline structure stb_image's HDR decoder reads and checks every byte it
// will ask for is there. stb reads zeros past the end of its input and loops forever on a zero run
// count, so unvalidated truncated or corrupt files would decode garbage or hang.
void validate_rgbe(const std::string& path, const Bytes& d, const ImageReadOptions& o, std::uint64_t& width,
                   std::uint64_t& height) {
  std::size_t pos = 0;
  auto line = [&]() {
    std::string s;
    while (pos < d.size() && d[pos] != '\n') {
      if (s.size() >= 1023) fail(path, "Radiance header line longer than 1023 characters (corrupt header)");
      s.push_back(char(d[pos++]));
    }
    if (pos >= d.size()) fail(path, "Radiance header truncated (no end of line)");
    ++pos;
    return s;
  };
  const std::string magic = line();
  if (magic != "#?RADIANCE" && magic != "#?RGBE") fail(path, "not a Radiance .hdr file (first line '" + magic + "')");
  bool format_ok = false;
  for (;;) {
    const std::string s = line();
    if (s.empty()) break;
    if (s.rfind("FORMAT=", 0) == 0) {
      if (s != "FORMAT=32-bit_rle_rgbe")
        fail(path, "unsupported Radiance pixel format '" + s.substr(7) + "' (only 32-bit_rle_rgbe is read)");
      format_ok = true;
    }
  }
  if (!format_ok) fail(path, "Radiance header has no FORMAT=32-bit_rle_rgbe line");
  std::string res = line();
  while (!res.empty() && (res.back() == ' ' || res.back() == '\r' || res.back() == '\t')) res.pop_back();
  unsigned long long h = 0, w = 0;
  char tail = 0;
  if (std::sscanf(res.c_str(), "-Y %llu +X %llu%c", &h, &w, &tail) != 2)
    fail(path, "unsupported Radiance resolution line '" + res + "' (only the standard '-Y height +X width' is read)");
  height = h;
  width = w;
  check_size(path, width, height, o);
  const std::uint64_t pixels = width * height;
  auto flat_rest = [&](std::uint64_t from_pixel, std::size_t at) {
    // stb decodes everything from here on as flat 4-byte pixels
    const std::uint64_t need = (pixels - from_pixel) * 4;
    if (d.size() - at < need) fail(path, "truncated Radiance raster (flat pixels)");
  };
  if (width < 8 || width >= 32768) return flat_rest(0, pos);
  for (std::uint64_t j = 0; j < height; ++j) {
    if (d.size() - pos < 4) fail(path, "truncated Radiance raster at scanline " + std::to_string(j));
    const unsigned char c1 = d[pos], c2 = d[pos + 1], hi = d[pos + 2];
    if (c1 != 2 || c2 != 2 || (hi & 0x80)) {
      if (j != 0) fail(path, "corrupt Radiance raster: scanline " + std::to_string(j) + " is not run-length encoded");
      return flat_rest(1, pos + 4);  // the 4 bytes just read are pixel 0
    }
    const std::uint64_t len = (std::uint64_t(hi) << 8) | d[pos + 3];
    if (len != width)
      fail(path, "corrupt Radiance raster: scanline " + std::to_string(j) + " has length " + std::to_string(len) +
                     ", expected " + std::to_string(width));
    pos += 4;
    for (int k = 0; k < 4; ++k) {
      std::uint64_t i = 0;
      while (i < width) {
        if (pos >= d.size()) fail(path, "truncated Radiance raster at scanline " + std::to_string(j));
        const unsigned count = d[pos++];
        if (count > 128) {
          if (count - 128 > width - i)
            fail(path, "corrupt Radiance raster: run past the end of scanline " + std::to_string(j));
          if (pos >= d.size()) fail(path, "truncated Radiance raster at scanline " + std::to_string(j));
          ++pos;
          i += count - 128;
        } else {
          if (count == 0) fail(path, "corrupt Radiance raster: zero-length run in scanline " + std::to_string(j));
          if (count > width - i)
            fail(path, "corrupt Radiance raster: dump past the end of scanline " + std::to_string(j));
          if (d.size() - pos < count) fail(path, "truncated Radiance raster at scanline " + std::to_string(j));
          pos += count;
          i += count;
        }
      }
    }
  }
}

Image decode_hdr(const std::string& path, const Bytes& d, const ImageReadOptions& o) {
  std::uint64_t width = 0, height = 0;
  validate_rgbe(path, d, o, width, height);
  if (d.size() > std::size_t(std::numeric_limits<int>::max())) fail(path, "Radiance file larger than 2 GiB");
  int w = 0, h = 0, comp = 0;
  float* data = stbi_loadf_from_memory(d.data(), int(d.size()), &w, &h, &comp, 3);
  if (!data) fail(path, std::string("stb_image could not decode it: ") + stbi_failure_reason());
  Image img;
  img.width = std::size_t(w);
  img.height = std::size_t(h);
  img.rgb.assign(data, data + std::size_t(w) * std::size_t(h) * 3);
  stbi_image_free(data);
  if (img.width != width || img.height != height)
    fail(path, "stb_image decoded a different size than the header gives");
  check_finite(path, img, o);
  return img;
}

// ---------------------------------------------------------------------------------------------- EXR

// The file is read into memory once and OpenEXR reads from this stream; past-the-end reads throw,
// which OpenEXR turns into a clean exception for truncated files.
class MemoryIStream : public Imf::IStream {
 public:
  MemoryIStream(const std::string& name, const Bytes& d) : Imf::IStream(name.c_str()), d_(d) {}
  bool read(char c[], int n) override {
    if (n < 0 || std::uint64_t(n) > d_.size() - pos_) throw std::runtime_error("unexpected end of file");
    std::memcpy(c, d_.data() + pos_, std::size_t(n));
    pos_ += std::uint64_t(n);
    return pos_ < d_.size();
  }
  std::uint64_t tellg() override { return pos_; }
  void seekg(std::uint64_t pos) override {
    if (pos > d_.size()) throw std::runtime_error("seek past the end of file");
    pos_ = pos;
  }

 private:
  const Bytes& d_;
  std::uint64_t pos_ = 0;
};

// Scanlines per chunk of each OpenEXR compression (NO, RLE, ZIPS, ZIP, PIZ, PXR24, B44, B44A, DWAA,
// DWAB); 0 for a value this check does not know (OpenEXR then judges the file itself).
int lines_per_chunk(int compression) {
  static const int lines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
  return compression >= 0 && compression < 10 ? lines[compression] : 0;
}

// A single-part scanline file: the line-offset table follows the header, and each chunk starts
// with its y and its data size. OpenEXR trusts an invalid table enough to rebuild it from the
// chunks and allocates what their sizes declare, so every offset and size must fit in the file.
void check_line_offsets(const std::string& path, const Bytes& d, std::size_t table, std::uint64_t height,
                        int compression) {
  const int lines = lines_per_chunk(compression);
  if (lines == 0) return;
  const std::uint64_t chunks = (height + std::uint64_t(lines) - 1) / std::uint64_t(lines);
  if (table > d.size() || chunks > (d.size() - table) / 8)
    fail(path, "truncated OpenEXR file (its line-offset table of " + std::to_string(chunks) +
                   " chunks does not fit in the file)");
  const std::uint64_t first = table + 8 * chunks;
  for (std::uint64_t c = 0; c < chunks; ++c) {
    std::uint64_t at;
    std::memcpy(&at, d.data() + table + 8 * c, 8);
    if (at < first || at > d.size() || d.size() - at < 8)
      fail(path, "truncated or corrupt OpenEXR file (chunk " + std::to_string(c) + " has offset " + std::to_string(at) +
                     ", outside the file's " + std::to_string(d.size()) + " bytes)");
    std::int32_t size;
    std::memcpy(&size, d.data() + at + 4, 4);
    if (size < 0 || std::uint64_t(size) > d.size() - at - 8)
      fail(path, "truncated or corrupt OpenEXR file (chunk " + std::to_string(c) + " declares " + std::to_string(size) +
                     " bytes, the file has " + std::to_string(d.size() - at - 8) + " left)");
  }
}

// Walks every attribute of every header (name\0 type\0 int32 size, value) before OpenEXR sees the
// file: OpenEXR allocates an attribute's declared size, a tile buffer and line-offset tables from
// these numbers before reading the data, so a 1 KB file could make it allocate gigabytes. Every
// declared size must fit in the file; the dataWindow and the tile size must be within the limits.
void exr_precheck(const std::string& path, const Bytes& d, const ImageReadOptions& o) {
  if (d.size() < 8) fail(path, "truncated OpenEXR file (no version field)");
  const std::uint32_t version =
      std::uint32_t(d[4]) | std::uint32_t(d[5]) << 8 | std::uint32_t(d[6]) << 16 | std::uint32_t(d[7]) << 24;
  if ((version & 0xff) != 2) fail(path, "unsupported OpenEXR file version " + std::to_string(version & 0xff));
  if (version & 0x800) fail(path, "deep OpenEXR images are not environment maps (deep data flag set)");
  const bool multipart = (version & 0x1000) != 0;
  std::size_t pos = 8;
  auto cstring = [&](const char* what) {
    std::string s;
    while (pos < d.size() && d[pos] != 0) {
      if (s.size() > 255) fail(path, std::string("corrupt OpenEXR header (") + what + " too long)");
      s.push_back(char(d[pos++]));
    }
    if (pos >= d.size()) fail(path, "truncated OpenEXR header");
    ++pos;
    return s;
  };
  auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, d.data() + at, 4);  // little-endian file; x86/ARM hosts are little-endian too
    return v;
  };
  for (int part = 0;; ++part) {
    if (multipart && part > 0 && pos < d.size() && d[pos] == 0) break;  // the empty header ends the list
    bool has_window = false, tiled = (version & 0x200) != 0;
    std::uint64_t texels = 0, tile_texels = 0, height = 0;
    int compression = 3;  // OpenEXR's default when the attribute is absent: ZIP
    for (;;) {
      const std::string name = cstring("attribute name");
      if (name.empty()) break;
      const std::string type = cstring("attribute type");
      if (d.size() - pos < 4) fail(path, "truncated OpenEXR header");
      const std::int32_t size = std::int32_t(u32(pos));
      pos += 4;
      if (size < 0 || std::uint64_t(size) > d.size() - pos)
        fail(path, "corrupt OpenEXR header (attribute '" + name + "' declares " + std::to_string(size) +
                       " bytes, the file has " + std::to_string(d.size() - pos) + " left)");
      if (name == "dataWindow") {
        if (type != "box2i" || size != 16) fail(path, "corrupt OpenEXR header (dataWindow is not a box2i)");
        std::int32_t b[4];
        std::memcpy(b, d.data() + pos, 16);
        const std::int64_t w = std::int64_t(b[2]) - b[0] + 1, h = std::int64_t(b[3]) - b[1] + 1;
        if (w <= 0 || h <= 0) fail(path, "OpenEXR dataWindow is empty");
        check_size(path, std::uint64_t(w), std::uint64_t(h), o);
        texels = std::uint64_t(w) * std::uint64_t(h);
        height = std::uint64_t(h);
        has_window = true;
      } else if (name == "compression" && type == "compression" && size == 1) {
        compression = d[pos];
      } else if (type == "tiledesc") {
        if (size != 9) fail(path, "corrupt OpenEXR header (tiledesc is not 9 bytes)");
        const std::uint64_t tx = u32(pos), ty = u32(pos + 4);
        if (tx == 0 || ty == 0 || tx > o.max_dimension || ty > o.max_dimension)
          fail(path, "OpenEXR tile size " + std::to_string(tx) + "x" + std::to_string(ty) + " is out of range");
        tile_texels = tx * ty;
        tiled = true;
      }
      pos += std::size_t(size);
    }
    if (!has_window) fail(path, "OpenEXR header has no dataWindow attribute");
    // OpenEXR allocates whole tiles: one far larger than the image is a hostile header, not a layout.
    if (tile_texels > std::max<std::uint64_t>(texels, 1u << 16))
      fail(path, "OpenEXR tiles of " + std::to_string(tile_texels) + " texels for an image of " +
                     std::to_string(texels) + " texels (corrupt header)");
    if (!multipart) {
      if (!tiled) check_line_offsets(path, d, pos, height, compression);
      break;
    }
  }
}

Image decode_exr(const std::string& path, const Bytes& d, const ImageReadOptions& o) {
  exr_precheck(path, d, o);
  const int threads = o.threads > 0 ? o.threads : default_thread_count();
  // OpenEXR decodes line buffers on its process-wide pool; create one only if the application has not.
  if (Imf::globalThreadCount() == 0 && threads > 1) Imf::setGlobalThreadCount(threads);
  Image img;
  try {
    MemoryIStream stream(path, d);
    Imf::InputFile file(stream, std::max(1, Imf::globalThreadCount()));
    const Imath::Box2i dw = file.header().dataWindow();
    img.width = std::size_t(std::int64_t(dw.max.x) - dw.min.x + 1);
    img.height = std::size_t(std::int64_t(dw.max.y) - dw.min.y + 1);
    const Imf::ChannelList& ch = file.header().channels();
    const bool has_rgb = ch.findChannel("R") || ch.findChannel("G") || ch.findChannel("B");
    const bool has_y = ch.findChannel("Y") != nullptr;
    if (!has_rgb && !has_y) {
      std::string names;
      for (auto it = ch.begin(); it != ch.end(); ++it) names += std::string(names.empty() ? "" : ", ") + it.name();
      fail(path, "OpenEXR file has no R, G, B or Y channel (channels: " + (names.empty() ? "none" : names) + ")");
    }
    if (!has_rgb && (ch.findChannel("RY") || ch.findChannel("BY")))
      fail(path, "OpenEXR luminance/chroma (Y, RY, BY) files are not supported; convert it to RGB");
    for (const char* c : {"R", "G", "B", "Y"}) {
      const Imf::Channel* info = ch.findChannel(c);
      if (info && (info->xSampling != 1 || info->ySampling != 1))
        fail(path, std::string("OpenEXR channel ") + c + " is subsampled (luminance/chroma files are not supported)");
    }
    img.rgb.resize(img.width * img.height * 3);
    Imf::FrameBuffer fb;
    const std::size_t xs = 3 * sizeof(float), ys = xs * img.width;
    char* base = reinterpret_cast<char*>(img.rgb.data());
    if (has_rgb) {
      fb.insert("R", Imf::Slice::Make(Imf::FLOAT, base, dw, xs, ys));
      fb.insert("G", Imf::Slice::Make(Imf::FLOAT, base + sizeof(float), dw, xs, ys));
      fb.insert("B", Imf::Slice::Make(Imf::FLOAT, base + 2 * sizeof(float), dw, xs, ys));
    } else {
      fb.insert("Y", Imf::Slice::Make(Imf::FLOAT, base, dw, xs, ys));
    }
    file.setFrameBuffer(fb);
    file.readPixels(dw.min.y, dw.max.y);
    if (!has_rgb)
      for (std::size_t t = 0; t < img.width * img.height; ++t) img.rgb[3 * t + 1] = img.rgb[3 * t + 2] = img.rgb[3 * t];
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    if (msg.rfind(path + ": ", 0) == 0) throw;
    fail(path, "OpenEXR could not read it: " + msg);
  } catch (const std::exception& e) {
    fail(path, std::string("OpenEXR could not read it: ") + e.what());
  }
  check_finite(path, img, o);
  return img;
}

enum class Format { hdr, exr, pfm, unknown };

Format sniff(const Bytes& d) {
  if (d.size() >= 4 && d[0] == 0x76 && d[1] == 0x2f && d[2] == 0x31 && d[3] == 0x01) return Format::exr;
  if (d.size() >= 2 && d[0] == '#' && d[1] == '?') return Format::hdr;
  if (d.size() >= 2 && d[0] == 'P' && (d[1] == 'F' || d[1] == 'f')) return Format::pfm;
  return Format::unknown;
}

Image read_as(const std::string& path, Format want, const ImageReadOptions& o) {
  const Bytes d = read_all(path);
  if (d.empty()) fail(path, "file is empty");
  const Format got = sniff(d);
  if (want != Format::unknown && got != want) {
    static const char* names[] = {"Radiance .hdr", "OpenEXR", "PFM", "unknown"};
    fail(path, std::string("is not a ") + names[int(want)] + " file (wrong magic bytes)");
  }
  switch (got) {
    case Format::hdr: return decode_hdr(path, d, o);
    case Format::exr: return decode_exr(path, d, o);
    case Format::pfm: return decode_pfm(path, d, o);
    default: break;
  }
  fail(path, "not a supported image file (expected Radiance .hdr, OpenEXR or PFM magic bytes)");
}

}  // namespace

Image read_image(const std::string& path, const ImageReadOptions& o) { return read_as(path, Format::unknown, o); }
Image read_hdr(const std::string& path, const ImageReadOptions& o) { return read_as(path, Format::hdr, o); }
Image read_exr(const std::string& path, const ImageReadOptions& o) { return read_as(path, Format::exr, o); }
Image read_pfm(const std::string& path, const ImageReadOptions& o) { return read_as(path, Format::pfm, o); }

}  // namespace cgaprt
