// Environment maps between parameterizations:
// pbrt-v4 reads a square equal-area octahedral map (Clarberg's mapping, as pbrt-v4's
// EqualAreaSquareToSphere), the others an equirectangular one. Both maps are in pbrt's
// light frame (+z up; equirect u = φ/2π with φ = atan2(y, x), v = θ/π, row 0 at θ = 0), so
// the light's transform stays as it is.
//
// The filter conserves energy exactly: each output pixel is the mean of the input over the
// pixel's solid angle, the input taken as constant over each of its texels (box
// reconstruction, box filter). The overlaps are computed exactly, not sampled: the mapping
// is equal-area, and within one octant it takes an equirect texel (a φ range times a cos θ
// range) to a quadrilateral with straight edges (constant θ is a line a + b = r, constant φ a
// ray from the centre), so an overlap is a clipped polygon's area. The total power Σ L·Ω
// then survives to rounding, and nothing depends on a random or stratified sample count.
// The input must be linear.
#pragma once
#include <array>

#include "ir/image.hpp"
#include "ir/transform.hpp"

namespace scenec {

// Square [0,1]² <-> unit direction, as pbrt-v4 maps them (u across, v down the image).
Vec3 equal_area_square_to_sphere(double u, double v);
std::array<double, 2> equal_area_sphere_to_square(const Vec3& d);

// Equirect (u, v) in [0,1]² <-> unit direction.
Vec3 equirect_to_sphere(double u, double v);
std::array<double, 2> sphere_to_equirect(const Vec3& d);

// Resolution 0: pbrt-v4's `imgtool makeequiarea` default for the square (the equirect
// width), and the same width back (height = width / 2).
Image equirect_to_equal_area(const Image& equirect, int resolution = 0);
Image equal_area_to_equirect(const Image& square, int width = 0);

// Σ L·Ω per colour channel: the map's power (a uniform map of 1 gives 4π).
std::array<double, 3> envmap_power(const Image& im, EnvMapping m);
// The direction of the centre of the texel with the largest channel sum.
Vec3 envmap_brightest_direction(const Image& im, EnvMapping m);
// The solid angle of texel (x, y).
double envmap_texel_solid_angle(const Image& im, EnvMapping m, int x, int y);
Vec3 envmap_texel_direction(const Image& im, EnvMapping m, int x, int y);

}  // namespace scenec
