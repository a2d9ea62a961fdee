// File: runtime/include/cgaprt/io/image.hpp
// Purpose: reading high-dynamic-range images (Radiance .hdr, OpenEXR .exr, PFM) into one float RGB
// layout for environment-map projection. Every error is a std::runtime_error whose message starts
// with the file name; nothing is allocated for an image before its header has been checked.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace cgaprt {

// RGB float32, row-major, TOP row first (row 0 is the top of the picture as a viewer sees it, whatever
// the file's own storage order: PFM's bottom-up rows are flipped), channels interleaved:
// rgb[(row * width + col) * 3 + c]. Greyscale files (PFM "Pf", EXR with only a Y channel) are
// replicated into R = G = B.
struct Image {
  std::size_t width = 0, height = 0;
  std::vector<float> rgb;
  std::size_t sanitized = 0;  // texels whose non-finite channels were replaced (only with sanitize_nonfinite)
};

struct ImageReadOptions {
  // NaN / +-Inf texels are an error naming the file. With sanitize_nonfinite = true every non-finite
  // channel value is replaced by 0 instead, and Image::sanitized counts the texels touched.
  bool sanitize_nonfinite = false;
  // Headers claiming more than this are refused before any allocation ("absurd size").
  std::size_t max_dimension = std::size_t{1} << 16;  // per side
  std::size_t max_texels = std::size_t{1} << 28;     // width * height (3 GiB of float RGB)
  // Decoding threads for OpenEXR (0 = default_thread_count()). Sets OpenEXR's global thread pool only
  // if it has none yet (it is process-wide; an application's own setting is left alone).
  int threads = 0;
};

// Format chosen by content (magic bytes), not by file extension:
//   "#?RADIANCE" / "#?RGBE" -> Radiance RGBE (decoded by stb_image; the header and the RLE stream are
//                              validated first, so truncated or corrupt files fail instead of hanging
//                              or silently decoding zeros). The EXPOSURE header is ignored, as most
//                              tools do; only the standard "-Y H +X W" orientation is accepted.
//   76 2F 31 01              -> OpenEXR (any compression OpenEXR 3 reads, including DWAA/DWAB; half,
//                              float or uint channels; scanline or tiled; the first part of a
//                              multi-part file). Channels R, G, B (a missing one reads as 0) or Y
//                              alone; luminance/chroma (RY, BY) and subsampled files are refused.
//   "PF" / "Pf"              -> Portable Float Map (negative scale = little-endian; |scale| ignored).
Image read_image(const std::string& path, const ImageReadOptions& options = {});

Image read_hdr(const std::string& path, const ImageReadOptions& options = {});
Image read_exr(const std::string& path, const ImageReadOptions& options = {});
Image read_pfm(const std::string& path, const ImageReadOptions& options = {});

}  // namespace cgaprt
