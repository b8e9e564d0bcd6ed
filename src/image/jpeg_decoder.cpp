// JPEG through libjpeg-turbo's TurboJPEG API, to 8-bit RGBA. A warning (a truncated or damaged
// stream that libjpeg would fill in grey) is an error here: half a texture is not a texture.
#include <turbojpeg.h>

#include "base/error.h"
#include "image/decoders.h"

namespace pipediff {
namespace {

struct Decompressor {
  tjhandle handle = tjInitDecompress();
  ~Decompressor() {
    if (handle) tjDestroy(handle);
  }
};

[[noreturn]] void fail(const std::string& path, tjhandle handle, const char* what) {
  const char* reason = handle ? tjGetErrorStr2(handle) : nullptr;
  throw InputError(path, 0,
                   std::string(what) + " (" + (reason && *reason ? reason : "no reason given") +
                       "); the file is damaged or truncated");
}

ImageSize header(const Decompressor& d, const std::string& bytes, const std::string& path) {
  if (!d.handle) throw InputError(path, 0, "cannot start the JPEG decoder (out of memory?)");
  int width = 0, height = 0, subsampling = 0, colourspace = 0;
  if (tjDecompressHeader3(d.handle, reinterpret_cast<const unsigned char*>(bytes.data()),
                          static_cast<unsigned long>(bytes.size()), &width, &height, &subsampling,
                          &colourspace) != 0) {
    fail(path, d.handle, "cannot read the JPEG header");
  }
  check_decoded_size(path, width, height);
  return {width, height};
}

}  // namespace

ImageSize jpeg_size(const std::string& bytes, const std::string& path) {
  const Decompressor d;
  return header(d, bytes, path);
}

Image decode_jpeg(const std::string& bytes, const std::string& path) {
  const Decompressor d;
  const ImageSize size = header(d, bytes, path);
  Image image(size.width, size.height);
  if (tjDecompress2(d.handle, reinterpret_cast<const unsigned char*>(bytes.data()),
                    static_cast<unsigned long>(bytes.size()),
                    reinterpret_cast<unsigned char*>(image.pixels.data()), size.width, 0,
                    size.height, TJPF_RGBA, TJFLAG_STOPONWARNING) != 0) {
    fail(path, d.handle, "cannot decode the JPEG");
  }
  return image;
}

}  // namespace pipediff
