// An image's pixels as the asset layer needs them: read only when a file must be
// converted for the target or an environment map resampled. Everything else in a scene
// stays a reference (DESIGN.md §2, "model only what a scene needs").
#pragma once
#include <cstdint>
#include <string_view>
#include <vector>

namespace scenec {

// File formats the asset layer reads and writes.
enum class ImageFormat : uint8_t { Unknown, Exr, Hdr, Pfm, Png, Jpeg, Tga, Bmp };

// The format a file name says (its extension, any case); Unknown when it says none we know.
ImageFormat image_format_from_name(std::string_view path);
std::string_view image_format_name(ImageFormat f);
std::string_view image_format_extension(ImageFormat f);  // ".exr", ".png", ...

struct Image {
  // What a stored value means. Srgb: an 8- or 16-bit code value scaled to [0, 1], still
  // gamma-encoded, as the file held it (a renderer decodes it when it reads the texture);
  // writing it back to an 8-bit file gives the same bytes. Linear: radiance or reflectance.
  enum class Encoding : uint8_t { Linear, Srgb };
  // How finely the file stored the values: the writer keeps at least this much.
  enum class Precision : uint8_t { U8, U16, Half, Float };

  int width = 0, height = 0, channels = 0;  // channels 1 (Y), 2 (YA), 3 (RGB) or 4 (RGBA)
  Encoding encoding = Encoding::Linear;
  Precision precision = Precision::Float;
  // Row-major, channels interleaved; row 0 is the image's top row (the first row of a PNG
  // or EXR, the last one stored in a PFM).
  std::vector<float> pixels;

  float& at(int x, int y, int c) { return pixels[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c)]; }
  float at(int x, int y, int c) const { return pixels[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c)]; }
  bool has_alpha() const { return channels == 2 || channels == 4; }
  int colour_channels() const { return has_alpha() ? channels - 1 : channels; }
};

// What a file's header says, without decoding its pixels.
struct ImageInfo {
  ImageFormat format = ImageFormat::Unknown;
  int width = 0, height = 0, channels = 0;
  Image::Precision precision = Image::Precision::U8;
  bool is_float() const { return precision == Image::Precision::Half || precision == Image::Precision::Float; }
};

// How an environment map's pixels cover the sphere of directions, in pbrt's light frame
// (DESIGN.md §2): Equirect u = φ/2π, v = θ/π (pbrt-v3, Mitsuba through its frame change,
// LuxRender "latlong"); EqualArea the square octahedral map pbrt-v4 reads; LuxAngular and
// LuxVCross LuxRender's light-probe and vertical-cross layouts.
enum class EnvMapping : uint8_t { None, Equirect, EqualArea, LuxAngular, LuxVCross };
std::string_view env_mapping_name(EnvMapping m);

// sRGB's transfer function (IEC 61966-2-1), both ways, on one value in [0, 1].
float srgb_to_linear(float v);
float linear_to_srgb(float v);

// The same image with linear values (sRGB code values decoded; alpha stays as it is).
Image linearized(const Image& im);

}  // namespace scenec
