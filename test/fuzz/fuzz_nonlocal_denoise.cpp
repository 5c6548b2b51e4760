// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target: the whole pipeline of CGAL::nonlocal_denoise_point_set() on a small point
// set and parameters decoded from the fuzz input.
//   clang++ -fsanitize=fuzzer,address,undefined (cmake -DNLD_BUILD_FUZZER=ON, scripts/fuzz.sh)
//
// Input layout (missing bytes read as 0):
//   byte 0  flags: 1 paper_faithful, 2 normals_are_oriented, 4 Parallel_if_available_tag,
//           8 nonlocal_neighbors(0) (the whole cluster), 16 number_of_neighbors(0) (from the data),
//           32 nonlocal_clusters(true) (the 48 nearest of the cluster)
//   byte 1  number_of_iterations = b % 4              byte 2  number_of_neighbors = 6 + b % 25
//   byte 3  grid_size = 3 + 2 (b % 5), odd 3..11       byte 4  grid_rotations = {1, 2, 4}[b % 3]
//   byte 5  scale 2^e of the small-integer coordinates, e from a table (0, ±12, ±600, 1016, -1040)
//   then records of 0..300 points, each a tag byte and its data: small-integer, planar and
//   16-bit coordinates, raw doubles (any bit pattern: NaN, inf, denormals, 1e308), a NaN or
//   infinite coordinate, copies of earlier points, and shapes (noisy sphere, plane, line,
//   coincident points). With normals_are_oriented each point also takes a normal byte
//   (zero, NaN, an axis, radial, of either sign).
//
// Asserted: no crash (ASan, UBSan); std::invalid_argument is the only exception, and only
// when there are fewer finite points than number_of_neighbors + 1 (the parameters are always
// valid), with the points untouched; no point or normal that was finite comes out NaN or
// infinite; a non-finite point is left bit for bit; no point moves farther than the diagonal
// of the bounding box of the input's finite points; with no iteration no point moves, with
// one a skipped point has not moved.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/nonlocal_denoise_point_set.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
namespace params = CGAL::Nonlocal_denoising::parameters;

const std::size_t max_points = 300;

struct Reader
{
  const std::uint8_t* data;
  std::size_t size, pos = 0;
  bool more() const { return pos < size; }
  std::uint8_t byte() { return pos < size ? data[pos++] : 0; }
  double signed8() { return double(std::int8_t(byte())); }
  double signed16() { const int lo = byte(), hi = byte(); return double(std::int16_t(lo | (hi << 8))); }
  double raw()
  {
    std::uint64_t bits = 0;
    for(int k = 0; k < 8; ++k) bits |= std::uint64_t(byte()) << (8 * k);
    double x;
    std::memcpy(&x, &bits, sizeof x);
    return x;
  }
};

[[noreturn]] void violated(const char* what, std::size_t i = std::size_t(-1))
{
  if(i == std::size_t(-1)) std::fprintf(stderr, "fuzz_nonlocal_denoise: %s\n", what);
  else std::fprintf(stderr, "fuzz_nonlocal_denoise: %s (point %zu)\n", what, i);
  std::abort();
}

bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }
bool finite(const Vector& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
bool same_bits(const Point& a, const Point& b)
{
  const double x[3] = {a.x(), a.y(), a.z()}, y[3] = {b.x(), b.y(), b.z()};
  return std::memcmp(x, y, sizeof x) == 0;
}

struct Input
{
  std::vector<Point> points;
  std::vector<Vector> normals;
  unsigned iterations = 0, k = 6, M = 3, rotations = 1;
  bool paper = false, oriented = false, parallel = false, whole_cluster = false, clusters = false;
};

Input decode(const std::uint8_t* data, std::size_t size)
{
  Reader in{data, size};
  Input out;
  const std::uint8_t flags = in.byte();
  out.paper = flags & 1;
  out.oriented = flags & 2;
  out.parallel = flags & 4;
  out.whole_cluster = flags & 8;
  out.clusters = flags & 32;
  out.iterations = in.byte() % 4;
  out.k = 6 + in.byte() % 25;
  if(flags & 16) out.k = 0;
  out.M = 3 + 2 * (in.byte() % 5);
  const unsigned rot[3] = {1, 2, 4};
  out.rotations = rot[in.byte() % 3];
  const int exponents[8] = {0, 0, -12, 12, -600, 600, 1016, -1040};
  const int e = exponents[in.byte() % 8];
  auto scaled = [e](double c) { return std::ldexp(c / 64., e); };
  const double special[3] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};

  auto add = [&](const Point& p) {
    if(out.points.size() >= max_points) return;
    out.points.push_back(p);
    Vector n(0, 0, 1);
    if(out.oriented)
    {
      const std::uint8_t b = in.byte();
      const double s = b & 128 ? -1. : 1.;
      switch(b % 8)
      {
        case 0: n = Vector(0, 0, 0); break;
        case 1: n = Vector(special[(b >> 3) % 3], 0, 1); break;
        case 2: n = Vector(s, 0, 0); break;
        case 3: n = Vector(0, s, 0); break;
        case 4: n = Vector(0, 0, s); break;
        default: // radial, as on a sphere about the origin; zero at the origin
          n = finite(p) ? s * (p - CGAL::ORIGIN) : Vector(0, 0, 1);
      }
    }
    out.normals.push_back(n);
  };

  while(in.more() && out.points.size() < max_points)
  {
    const std::uint8_t tag = in.byte();
    switch(tag % 16)
    {
      case 0: // a shape of 1..64 points
      {
        const std::uint8_t kind = in.byte(), count = 1 + in.byte() % 64, noise = in.byte();
        std::uint32_t state = 1 + in.byte(); // a small LCG: deterministic noise
        auto jitter = [&]() {
          state = state * 1664525u + 1013904223u;
          return (double(state >> 8) / double(1u << 24) - 0.5) * double(noise % 32) / 256.;
        };
        for(unsigned i = 0; i < count; ++i)
        {
          double x = 0, y = 0, z = 0;
          switch(kind % 4)
          {
            case 0: // sphere of radius 64 (in 1/64 units: 1)
            {
              const double t = 1 - 2 * (i + 0.5) / count, r = std::sqrt(1 - t * t), a = 2.399963229728653 * i;
              x = r * std::cos(a), y = r * std::sin(a), z = t;
              break;
            }
            case 1: x = double(i % 8) / 8, y = double(i / 8) / 8; break; // a plane patch
            case 2: x = double(i) / 16, y = 2 * x, z = 3 * x; break;    // a line
            default: x = y = z = 0.5;                                   // coincident points
          }
          add(Point(scaled(64 * (x + jitter())), scaled(64 * (y + jitter())), scaled(64 * (z + jitter()))));
        }
        break;
      }
      case 9:
      case 10: { const double x = in.signed8(), y = in.signed8(); add(Point(scaled(x), scaled(y), 0)); break; }
      case 11: { const double x = in.raw(), y = in.raw(), z = in.raw(); add(Point(x, y, z)); break; }
      case 12:
      {
        const std::uint8_t which = in.byte();
        double c[3] = {scaled(in.signed8()), scaled(in.signed8()), scaled(in.signed8())};
        c[which % 3] = special[(which / 3) % 3];
        add(Point(c[0], c[1], c[2]));
        break;
      }
      case 13:
        if(!out.points.empty()) { const Point p = out.points[in.byte() % out.points.size()]; add(p); }
        break;
      case 14: { const double x = in.signed16(), y = in.signed16(), z = in.signed16(); add(Point(scaled(x / 256), scaled(y / 256), scaled(z / 256))); break; }
      case 15:
        if(!out.points.empty()) { const Point p = out.points.back(); for(int c = in.byte() % 8; c > 0; --c) add(p); }
        break;
      default: { const double x = in.signed8(), y = in.signed8(), z = in.signed8(); add(Point(scaled(x), scaled(y), scaled(z))); }
    }
  }
  return out;
}

/// sqrt(a² + b² + c²) without overflow or underflow.
double length(double a, double b, double c)
{
  const double m = (std::max)({std::abs(a), std::abs(b), std::abs(c)});
  if(!(m > 0) || !std::isfinite(m)) return m;
  a /= m, b /= m, c /= m;
  return m * std::sqrt(a * a + b * b + c * c);
}

template <typename Tag>
void run(const Input& input)
{
  std::vector<Point> points = input.points;
  std::vector<Vector> normals = input.normals;
  std::vector<std::size_t> range(points.size());
  for(std::size_t i = 0; i < range.size(); ++i) range[i] = i;
  std::vector<char> skipped(points.size(), 7);

  // The points the call needs: number_of_neighbors + 1, the least adaptive k + 1 for 0.
  const std::size_t needed = (input.k > 0 ? input.k : CGAL::Nonlocal_denoising::constants::k_min) + 1;
  std::size_t n_finite = 0;
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for(const Point& p : points)
    if(finite(p))
    {
      ++n_finite;
      for(int a = 0; a < 3; ++a) lo[a] = (std::min)(lo[a], p[a]), hi[a] = (std::max)(hi[a], p[a]);
    }
  // Halves, so that the extent of coordinates near ±1.8e308 does not overflow.
  const double half_diagonal = n_finite ? length(hi[0] / 2 - lo[0] / 2, hi[1] / 2 - lo[1] / 2, hi[2] / 2 - lo[2] / 2) : 0.;

  CGAL::Nonlocal_denoising::Report report;
  try
  {
    report = CGAL::nonlocal_denoise_point_set<Tag>(
      range, params::point_map(CGAL::make_property_map(points))
               .normal_map(CGAL::make_property_map(normals))
               .number_of_iterations(input.iterations)
               .number_of_neighbors(input.k)
               .grid_size(input.M)
               .grid_rotations(input.rotations)
               .nonlocal_neighbors(input.whole_cluster || input.paper ? 0 : 48)
               .nonlocal_clusters(input.clusters)
               .paper_faithful(input.paper)
               .normals_are_oriented(input.oriented)
               .skipped_map(CGAL::make_property_map(skipped)));
  }
  catch(const std::invalid_argument&)
  {
    if(!(n_finite > 0 && n_finite < needed)) violated("std::invalid_argument with valid parameters and enough points");
    for(std::size_t i = 0; i < points.size(); ++i)
      if(!same_bits(points[i], input.points[i])) violated("a point changed before std::invalid_argument", i);
    return;
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "fuzz_nonlocal_denoise: exception %s\n", e.what());
    violated("an exception other than std::invalid_argument");
  }
  if(n_finite > 0 && n_finite < needed) violated("too few points, but no std::invalid_argument");
  if(!report.completed) violated("not completed");
  if(report.number_of_points != points.size() || report.number_of_skipped_points > points.size())
    violated("inconsistent report");

  std::size_t n_skipped = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const Point& a = input.points[i];
    const Point& b = points[i];
    if(skipped[i] != 0 && skipped[i] != 1) violated("skipped_map not written", i);
    n_skipped += skipped[i] == 1;
    if(!finite(a))
    {
      if(!same_bits(a, b) || skipped[i] != 1) violated("a non-finite point was touched or not reported", i);
      continue;
    }
    if(!finite(b)) violated("a finite point came out NaN or infinite", i);
    if(finite(input.normals[i]) && !finite(normals[i])) violated("a finite normal came out NaN or infinite", i);
    const double moved = length(b.x() / 2 - a.x() / 2, b.y() / 2 - a.y() / 2, b.z() / 2 - a.z() / 2);
    if(!(moved <= half_diagonal)) violated("a point moved farther than the diagonal of the input's bounding box", i);
    if(input.iterations == 0 && !same_bits(a, b)) violated("a point moved with number_of_iterations(0)", i);
    if(skipped[i] == 1 && input.iterations <= 1 && !same_bits(a, b)) violated("a skipped point moved", i);
  }
  if(n_skipped != report.number_of_skipped_points) violated("skipped_map and report disagree");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const Input input = decode(data, size);
  if(input.parallel) run<CGAL::Parallel_if_available_tag>(input);
  else run<CGAL::Sequential_tag>(input);
  return 0;
}
