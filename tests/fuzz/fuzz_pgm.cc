// libFuzzer target: the PGM reader (core/map_io/pgm_image.h) on arbitrary bytes. A success
// must hold exactly width × height pixels within maxval.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/map_io/pgm_image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const trajlab::ReadResult<trajlab::PgmImage> image = trajlab::ParsePgm(bytes, "fuzz.pgm");
  if (!image.ok()) {
    if (image.message.empty()) std::abort();  // every failure says why
    return 0;
  }
  const trajlab::PgmImage& p = image.value;
  if (p.width <= 0 || p.height <= 0 || p.maxval < 1 || p.maxval > 255) std::abort();
  for (int y = 0; y < p.height; ++y) {
    for (int x = 0; x < p.width; ++x) {
      if (p.At(x, y) > p.maxval) std::abort();
    }
  }
  return 0;
}
