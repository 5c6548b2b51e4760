// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point files read and written in one pass, point by point, so that memory does not grow
// with the file: .xyz (x y z [nx ny nz] per line) and binary little-endian .ply.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_POINT_FILES_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_POINT_FILES_H

#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// A file error: one line, naming the file.
struct File_error : std::runtime_error
{
  explicit File_error(const std::string& what) : std::runtime_error(what) {}
};

inline std::string errno_text() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }

/// A FILE* closed on destruction.
struct File
{
  std::FILE* f = nullptr;
  File() = default;
  File(const std::string& path, const char* mode) : f(std::fopen(path.c_str(), mode)) {}
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  File(File&& o) noexcept : f(o.f) { o.f = nullptr; }
  File& operator=(File&& o) noexcept { std::swap(f, o.f); return *this; }
  ~File() { if(f) std::fclose(f); }
  explicit operator bool() const { return f != nullptr; }
  /// Closes and reports whether every buffered byte reached the file.
  bool close()
  {
    if(!f) return true;
    const bool ok = std::fflush(f) == 0 && !std::ferror(f);
    const bool closed = std::fclose(f) == 0;
    f = nullptr;
    return ok && closed;
  }
};

enum class Point_format { xyz, ply };

/// One scalar property of the vertex element of a binary PLY file.
struct Ply_property
{
  std::string name;
  char type = 'd'; // 'c' int8, 'C' uint8, 's' int16, 'S' uint16, 'i' int32, 'I' uint32, 'f' float, 'd' double
  std::size_t offset = 0;
  static std::size_t size_of(char t) { return t == 'c' || t == 'C' ? 1 : t == 's' || t == 'S' ? 2 : t == 'd' ? 8 : 4; }
  static char type_of(const std::string& w)
  {
    if(w == "char" || w == "int8") return 'c';
    if(w == "uchar" || w == "uint8") return 'C';
    if(w == "short" || w == "int16") return 's';
    if(w == "ushort" || w == "uint16") return 'S';
    if(w == "int" || w == "int32") return 'i';
    if(w == "uint" || w == "uint32") return 'I';
    if(w == "float" || w == "float32") return 'f';
    if(w == "double" || w == "float64") return 'd';
    return 0;
  }
  double get(const char* record) const
  {
    const char* p = record + offset;
    switch(type)
    {
      case 'c': { std::int8_t v; std::memcpy(&v, p, 1); return v; }
      case 'C': { std::uint8_t v; std::memcpy(&v, p, 1); return v; }
      case 's': { std::int16_t v; std::memcpy(&v, p, 2); return v; }
      case 'S': { std::uint16_t v; std::memcpy(&v, p, 2); return v; }
      case 'i': { std::int32_t v; std::memcpy(&v, p, 4); return v; }
      case 'I': { std::uint32_t v; std::memcpy(&v, p, 4); return v; }
      case 'f': { float v; std::memcpy(&v, p, 4); return v; }
      default: { double v; std::memcpy(&v, p, 8); return v; }
    }
  }
  /// Writes `v` (a coordinate or a normal: float and double properties only, see Ply_layout).
  void set(char* record, double v) const
  {
    if(type == 'f') { const float x = float(v); std::memcpy(record + offset, &x, 4); }
    else std::memcpy(record + offset, &v, 8);
  }
};

/// The header of a binary little-endian PLY file whose first element is the vertices.
struct Ply_layout
{
  std::vector<std::string> lines; // the header, "ply" to "end_header", without line ends
  std::size_t vertex_line = 0;    // index of "element vertex N"
  std::size_t last_vertex_property_line = 0;
  std::size_t count = 0, record_size = 0;
  std::vector<Ply_property> properties;
  int x = -1, y = -1, z = -1, nx = -1, ny = -1, nz = -1; // indices in `properties`
  bool has_normals() const { return nx >= 0 && ny >= 0 && nz >= 0; }
};

/// Reads the points of a .xyz or binary little-endian .ply file one by one.
/// .xyz: x y z [nx ny nz] per line, '#' comments, an optional count on the first line, nan and
/// inf allowed. .ply: binary little endian, the vertex element first, scalar properties only,
/// x y z float or double (and nx ny nz, if there, too); the bytes after the vertices (faces,
/// other elements) are kept, for the writer to copy.
class Point_file_reader
{
  std::string m_path;
  File m_file;
  Point_format m_format;
  Ply_layout m_ply;
  std::vector<char> m_record;
  std::size_t m_read = 0, m_line = 0;
  bool m_normals = false;
  std::string m_text;

  [[noreturn]] void fail(const std::string& why) const { throw File_error("cannot read points from " + m_path + ": " + why); }

  void read_ply_header()
  {
    char buffer[4096];
    bool in_vertex = false;
    for(;;)
    {
      if(!std::fgets(buffer, sizeof buffer, m_file.f)) fail("the PLY header does not end (no end_header)");
      std::string line(buffer);
      while(!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
      m_ply.lines.push_back(line);
      std::istringstream words(line);
      std::string w;
      words >> w;
      if(m_ply.lines.size() == 1 && w != "ply") fail("not a PLY file");
      if(w == "format")
      {
        std::string f;
        words >> f;
        if(f != "binary_little_endian")
          fail("a " + f + " PLY file; the tiled path reads binary little-endian PLY and .xyz (convert it, or process it in memory)");
      }
      else if(w == "element")
      {
        std::string name;
        std::size_t n = 0;
        words >> name >> n;
        in_vertex = m_ply.vertex_line == 0;
        if(in_vertex)
        {
          if(name != "vertex") fail("the first element is '" + name + "', not 'vertex'");
          m_ply.vertex_line = m_ply.lines.size() - 1;
          m_ply.count = n;
          m_ply.last_vertex_property_line = m_ply.vertex_line;
        }
      }
      else if(w == "property" && in_vertex)
      {
        std::string type, name;
        words >> type >> name;
        if(type == "list") fail("a list property in the vertex element");
        Ply_property p;
        p.type = Ply_property::type_of(type);
        if(!p.type) fail("unknown property type '" + type + "'");
        p.name = name;
        p.offset = m_ply.record_size;
        m_ply.record_size += Ply_property::size_of(p.type);
        const int index = int(m_ply.properties.size());
        if(name == "x") m_ply.x = index;
        if(name == "y") m_ply.y = index;
        if(name == "z") m_ply.z = index;
        if(name == "nx") m_ply.nx = index;
        if(name == "ny") m_ply.ny = index;
        if(name == "nz") m_ply.nz = index;
        m_ply.properties.push_back(p);
        m_ply.last_vertex_property_line = m_ply.lines.size() - 1;
      }
      else if(w == "end_header") break;
    }
    if(m_ply.vertex_line == 0) fail("no vertex element");
    if(m_ply.x < 0 || m_ply.y < 0 || m_ply.z < 0) fail("the vertices have no x, y, z");
    for(int c : {m_ply.x, m_ply.y, m_ply.z, m_ply.nx, m_ply.ny, m_ply.nz})
      if(c >= 0 && m_ply.properties[c].type != 'f' && m_ply.properties[c].type != 'd')
        fail("x, y, z (and nx, ny, nz) must be float or double");
    m_normals = m_ply.has_normals();
    m_record.resize(m_ply.record_size);
  }

public:
  explicit Point_file_reader(const std::string& path, Point_format format) : m_path(path), m_format(format)
  {
    errno = 0;
    m_file = File(path, "rb");
    if(!m_file) throw File_error("cannot read " + path + errno_text());
    if(format == Point_format::ply) read_ply_header();
  }

  Point_format format() const { return m_format; }
  const Ply_layout& ply() const { return m_ply; }
  /// Whether the file has normals: PLY nx ny nz; on .xyz, known after the first point.
  bool has_normals() const { return m_normals; }
  /// The raw record of the last point read (PLY).
  const std::vector<char>& record() const { return m_record; }
  std::size_t points_read() const { return m_read; }

  /// The next point; false at the end of the points. Throws File_error on a malformed or
  /// truncated file.
  bool next(Vec3& p, Vec3& n)
  {
    n = Vec3::Zero();
    if(m_format == Point_format::ply)
    {
      if(m_read == m_ply.count) return false;
      if(std::fread(m_record.data(), 1, m_record.size(), m_file.f) != m_record.size())
        fail("truncated: " + std::to_string(m_read) + " of the " + std::to_string(m_ply.count) + " vertices the header announces");
      const auto& P = m_ply.properties;
      p = Vec3(P[m_ply.x].get(m_record.data()), P[m_ply.y].get(m_record.data()), P[m_ply.z].get(m_record.data()));
      if(m_normals) n = Vec3(P[m_ply.nx].get(m_record.data()), P[m_ply.ny].get(m_record.data()), P[m_ply.nz].get(m_record.data()));
      ++m_read;
      return true;
    }
    char buffer[1024];
    while(std::fgets(buffer, sizeof buffer, m_file.f))
    {
      ++m_line;
      const std::size_t length = std::strlen(buffer);
      if(length + 1 == sizeof buffer && buffer[length - 1] != '\n') fail("line " + std::to_string(m_line) + " is too long");
      const bool ended = length > 0 && buffer[length - 1] == '\n';
      double v[7];
      int count = 0;
      char* s = buffer;
      while(*s == ' ' || *s == '\t') ++s;
      if(*s == '#' || *s == '\n' || *s == '\r' || *s == 0) continue;
      for(;;)
      {
        while(*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') ++s;
        if(*s == 0) break;
        char* end = nullptr;
        const double x = std::strtod(s, &end);
        if(end == s || (*end != 0 && *end != ' ' && *end != '\t' && *end != '\r' && *end != '\n'))
          fail("line " + std::to_string(m_line) + " is not a point (x y z [nx ny nz])");
        if(count < 7) v[count] = x;
        ++count;
        s = end;
      }
      if(m_line == 1 && count == 1) continue; // the count
      if(!ended && !std::feof(m_file.f)) fail("line " + std::to_string(m_line) + " is too long");
      if(count != 3 && count != 6) fail("line " + std::to_string(m_line) + " is not a point (x y z [nx ny nz])");
      if(m_read == 0) m_normals = count == 6;
      else if((count == 6) != m_normals)
        fail("line " + std::to_string(m_line) + " has " + std::to_string(count) + " numbers, the first point " + (m_normals ? "6" : "3"));
      p = Vec3(v[0], v[1], v[2]);
      if(count == 6) n = Vec3(v[3], v[4], v[5]);
      ++m_read;
      return true;
    }
    if(std::ferror(m_file.f)) fail("read error" + errno_text());
    return false;
  }

  /// After the last point: the rest of the file (PLY: the other elements) to `out`.
  void copy_rest(std::FILE* out, const std::string& out_path)
  {
    if(m_format != Point_format::ply) return;
    char buffer[1 << 16];
    std::size_t got;
    while((got = std::fread(buffer, 1, sizeof buffer, m_file.f)) > 0)
      if(std::fwrite(buffer, 1, got, out) != got) throw File_error("cannot write " + out_path + errno_text());
  }
};

/// Writes points one by one in the format of the output's extension: .xyz (x y z nx ny nz,
/// 17 digits) or binary little-endian .ply: from a PLY input, its header and every property
/// of each vertex, the coordinates and normals replaced (nx ny nz added if it had none) and
/// the other elements copied; from a .xyz input, x y z nx ny nz as doubles.
class Point_file_writer
{
  std::string m_path;
  File m_file;
  Point_format m_format;
  const Ply_layout* m_in = nullptr; // the input's PLY layout, if it is a PLY file
  Ply_layout m_out;
  std::vector<char> m_record;

  void check(bool ok)
  {
    if(!ok) throw File_error("cannot write " + m_path + errno_text());
  }

public:
  /// `count`: the number of points that will be written.
  Point_file_writer(const std::string& path, Point_format format, const Point_file_reader& input, std::size_t count)
    : m_path(path), m_format(format)
  {
    errno = 0;
    m_file = File(path, "wb");
    check(bool(m_file));
    if(format == Point_format::xyz) return;
    std::vector<std::string> lines;
    if(input.format() == Point_format::ply)
    {
      m_in = &input.ply();
      m_out = *m_in;
      if(!m_out.has_normals())
      {
        const char type = m_out.properties[m_out.x].type;
        std::vector<std::string> added;
        for(const char* name : {"nx", "ny", "nz"})
        {
          Ply_property p;
          p.name = name;
          p.type = type;
          p.offset = m_out.record_size;
          m_out.record_size += Ply_property::size_of(type);
          m_out.properties.push_back(p);
          added.push_back(std::string("property ") + (type == 'f' ? "float " : "double ") + name);
        }
        m_out.nx = int(m_out.properties.size()) - 3;
        m_out.ny = m_out.nx + 1;
        m_out.nz = m_out.nx + 2;
        m_out.lines.insert(m_out.lines.begin() + std::ptrdiff_t(m_out.last_vertex_property_line) + 1, added.begin(), added.end());
      }
    }
    else
    {
      m_out.lines = {"ply", "format binary_little_endian 1.0", "element vertex " + std::to_string(count)};
      const char* names[] = {"x", "y", "z", "nx", "ny", "nz"};
      for(int c = 0; c < 6; ++c)
      {
        Ply_property p;
        p.name = names[c];
        p.type = 'd';
        p.offset = 8 * c;
        m_out.properties.push_back(p);
        m_out.lines.push_back(std::string("property double ") + names[c]);
      }
      m_out.record_size = 48;
      m_out.x = 0, m_out.y = 1, m_out.z = 2, m_out.nx = 3, m_out.ny = 4, m_out.nz = 5;
      m_out.lines.push_back("end_header");
    }
    for(const std::string& line : m_out.lines) check(std::fprintf(m_file.f, "%s\n", line.c_str()) >= 0);
    m_record.assign(m_out.record_size, 0);
  }

  /// One point: its position and normal; `input_record` the input's PLY record of the point
  /// (its other properties are kept), ignored otherwise.
  void write(const Vec3& p, const Vec3& n, const std::vector<char>& input_record)
  {
    if(m_format == Point_format::xyz)
    {
      check(std::fprintf(m_file.f, "%.17g %.17g %.17g %.17g %.17g %.17g\n", p.x(), p.y(), p.z(), n.x(), n.y(), n.z()) > 0);
      return;
    }
    if(m_in) std::memcpy(m_record.data(), input_record.data(), m_in->record_size);
    const auto& P = m_out.properties;
    const int c[6] = {m_out.x, m_out.y, m_out.z, m_out.nx, m_out.ny, m_out.nz};
    for(int i = 0; i < 3; ++i) P[c[i]].set(m_record.data(), p[i]);
    for(int i = 0; i < 3; ++i) P[c[3 + i]].set(m_record.data(), n[i]);
    check(std::fwrite(m_record.data(), 1, m_record.size(), m_file.f) == m_record.size());
  }

  /// The rest of a PLY input (its other elements), then closes the file; throws if a byte was not written.
  void finish(Point_file_reader& input)
  {
    if(m_format == Point_format::ply && m_in) input.copy_rest(m_file.f, m_path);
    errno = 0;
    check(m_file.close());
  }
};

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_POINT_FILES_H
