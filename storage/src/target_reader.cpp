// Target surfaces through OpenMesh: the bytes are checked strictly first (target_checks.hpp),
// then OpenMesh's reader for the format fills a plain polygon list through our own importer
// (no OpenMesh mesh: its half-edge structure would refuse non-manifold faces, which the user
// should be told about, not lose), and the result is cross-checked against the checks'
// counts. Binary STL is read by hand (target_stl_binary.cpp).

#include <algorithm>
#include <cctype>
#include <fstream>
#include <istream>
#include <mutex>
#include <streambuf>

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/Options.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "hexforge/kernel/huge_pages.hpp"
#include "hexforge/storage/target_surface.hpp"
#include "target_checks.hpp"
#include "target_stl_binary.hpp"

namespace hexforge::storage {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
namespace Attributes = OpenMesh::Attributes;

// Collects what an OpenMesh reader delivers, vertices and polygons, and ignores the rest
// (normals, colours, texture coordinates).
class PolygonCollector : public OpenMesh::IO::BaseImporter {
 public:
  std::vector<kernel::Vec3> points;
  std::vector<std::uint32_t> cornerStart{0};  // polygon p's corners: corners[cornerStart[p] ..]
  std::vector<std::int64_t> corners;

  VertexHandle add_vertex(const OpenMesh::Vec3f& p) override { return push({p[0], p[1], p[2]}); }
  VertexHandle add_vertex(const OpenMesh::Vec3d& p) override { return push({p[0], p[1], p[2]}); }
  VertexHandle add_vertex() override { return push({0, 0, 0}); }
  void set_point(VertexHandle v, const OpenMesh::Vec3f& p) override {
    if (v.is_valid() && std::size_t(v.idx()) < points.size()) points[std::size_t(v.idx())] = {p[0], p[1], p[2]};
  }
  FaceHandle add_face(const VHandles& vs) override {
    for (VertexHandle v : vs) corners.push_back(v.idx());
    cornerStart.push_back(std::uint32_t(corners.size()));
    return FaceHandle(int(cornerStart.size() - 2));
  }
  std::size_t n_vertices() const override { return points.size(); }
  std::size_t n_faces() const override { return cornerStart.size() - 1; }
  std::size_t n_edges() const override { return 0; }

  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<OpenMesh::Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(VertexHandle, const OpenMesh::Vec3d&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_color(VertexHandle, const OpenMesh::Vec4f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec2f&) override {}
  void set_status(VertexHandle, const Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec2f&) override {}
  void set_texcoord(VertexHandle, const OpenMesh::Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const OpenMesh::Vec3f&) override {}
  void set_status(HalfedgeHandle, const Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec3f&) override {}
  void set_color(EdgeHandle, const OpenMesh::Vec4f&) override {}
  void set_status(EdgeHandle, const Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_normal(FaceHandle, const OpenMesh::Vec3d&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4uc&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec3f&) override {}
  void set_color(FaceHandle, const OpenMesh::Vec4f&) override {}
  void set_status(FaceHandle, const Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  VertexHandle push(const kernel::Vec3& p) {
    points.push_back(p);
    return VertexHandle(int(points.size() - 1));
  }
};

// An istream over bytes already in memory, without copying them (std::spanstream is C++23).
class MemoryBuffer : public std::streambuf {
 public:
  explicit MemoryBuffer(std::string_view bytes) {
    char* p = const_cast<char*>(bytes.data());  // read only: the get area is never written
    setg(p, p, p + bytes.size());
  }

 protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override {
    char* target = (dir == std::ios_base::beg ? eback() : dir == std::ios_base::cur ? gptr() : egptr()) + off;
    if (target < eback() || target > egptr()) return pos_type(off_type(-1));
    setg(eback(), target, egptr());
    return pos_type(target - eback());
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode mode) override { return seekoff(off_type(pos), std::ios_base::beg, mode); }
};

const char* extensionOf(TargetFormat format) {
  switch (format) {
    case TargetFormat::Obj: return ".obj";
    case TargetFormat::Off: return ".off";
    case TargetFormat::Stl: return ".stl";
    case TargetFormat::Ply: return ".ply";
  }
  return "";
}

PolygonCollector readThroughOpenMesh(std::string_view bytes, TargetFormat format, bool binary, const std::string& source) {
  // OpenMesh's IOManager is a process-wide singleton that documents no thread safety.
  static std::mutex openMeshMutex;
  const std::lock_guard lock(openMeshMutex);
  // OpenMesh reports on its own streams (std::cerr by default). After the checks it has
  // nothing to say that the user needs, and a library must not print: silence them while
  // it reads, and restore what the host program had.
  struct QuietStream {
    OpenMesh::mostream& stream;
    bool wasEnabled = stream.is_enabled();
    explicit QuietStream(OpenMesh::mostream& s) : stream(s) { stream.disable(); }
    ~QuietStream() {
      if (wasEnabled) stream.enable();
    }
  };
  const QuietStream quietErr(omerr()), quietOut(omout()), quietLog(omlog());
  PolygonCollector collector;
  MemoryBuffer buffer(bytes);
  std::istream in(&buffer);
  OpenMesh::IO::Options options;
  if (binary) options += OpenMesh::IO::Options::Binary;
  // OpenMesh's OFF reader keeps what a header announces (colours, normals, binary) in a
  // member set by its private can_u_read(), which (in the OpenMesh sources read for this)
  // only the file-name path calls: reading from a stream, as here, leaves it at its default,
  // plain ASCII OFF, as long as nothing in the process reads OFF by file name (Hexforge
  // does not). The checks accept only plain ASCII OFF, so the two agree.
  if (!OpenMesh::IO::IOManager().read(in, extensionOf(format), collector, options))
    throw FileError(source, 0, "OpenMesh could not read the file");
  return collector;
}

// Polygons to triangles: repeated corners are collapsed, a polygon left with fewer than
// three is dropped (and counted), the rest is fanned from its first corner, which is exact
// for the convex polygons writers emit.
TargetRead triangulate(PolygonCollector&& polygons, std::size_t droppedBefore, const std::string& source) {
  TargetRead out;
  out.surface.points = std::move(polygons.points);
  std::size_t dropped = droppedBefore;
  std::vector<std::uint32_t> ring;
  for (std::size_t p = 0; p + 1 < polygons.cornerStart.size(); ++p) {
    ring.clear();
    for (std::uint32_t c = polygons.cornerStart[p]; c < polygons.cornerStart[p + 1]; ++c) {
      const std::int64_t v = polygons.corners[c];
      if (v < 0 || std::size_t(v) >= out.surface.points.size())
        throw FileError(source, 0, "face " + std::to_string(p + 1) + " names vertex " + std::to_string(v) +
                                       ", which OpenMesh did not read");
      if (ring.empty() || ring.back() != std::uint32_t(v)) ring.push_back(std::uint32_t(v));
    }
    while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
    bool any = false;
    for (std::size_t k = 1; k + 1 < ring.size(); ++k) {
      const std::array<std::uint32_t, 3> t{ring[0], ring[k], ring[k + 1]};
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) continue;  // a repeat that was not adjacent
      out.surface.triangles.push_back(t);
      any = true;
    }
    dropped += !any;
  }
  out.report.droppedFaces = dropped;
  return out;
}

void finishReport(TargetRead& read, const std::string& source) {
  for (std::size_t v = 0; v < read.surface.points.size(); ++v)
    if (!read.surface.points[v].allFinite())
      throw FileError(source, 0, "vertex " + std::to_string(v + 1) + " is not finite");
  if (read.surface.triangles.empty()) throw FileError(source, 0, "no face has three distinct corners");
  const std::size_t dropped = read.report.droppedFaces, merged = read.report.mergedCorners;
  read.report = inspectTargetSurface(read.surface);
  read.report.droppedFaces = dropped;
  read.report.mergedCorners = merged;
  if (read.report.degenerateTriangles == read.surface.triangles.size())
    throw FileError(source, 0, "every triangle has zero area");
  if (dropped)
    read.report.notes.push_back(std::to_string(dropped) + (dropped == 1 ? " face" : " faces") +
                                " with fewer than three distinct corners left out");
}

}  // namespace

std::optional<TargetFormat> targetFormatOf(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".obj") return TargetFormat::Obj;
  if (ext == ".off") return TargetFormat::Off;
  if (ext == ".stl") return TargetFormat::Stl;
  if (ext == ".ply") return TargetFormat::Ply;
  return std::nullopt;
}

TargetRead parseTargetSurface(std::string_view bytes, TargetFormat format, const std::string& source) {
  if (bytes.empty()) throw FileError(source, 0, "file is empty");
  if (format == TargetFormat::Stl) {
    // Binary by the size rule; otherwise it must be ASCII ("solid" first), and a file that
    // is neither is described by the size rule it broke.
    const std::size_t first = bytes.find_first_not_of(" \t\r\n");
    const bool ascii = first != std::string_view::npos && bytes.substr(first).starts_with("solid");
    if (detail::looksLikeBinaryStl(bytes) || !ascii) {
      detail::BinaryStl stl = detail::readBinaryStl(bytes, source);
      TargetRead read{.surface = {.points = std::move(stl.points), .triangles = std::move(stl.triangles)}};
      read.report.droppedFaces = stl.droppedTriangles;
      read.report.mergedCorners = stl.mergedCorners;
      finishReport(read, source);
      return read;
    }
  }
  detail::CheckedCounts counts;
  switch (format) {
    case TargetFormat::Obj: counts = detail::checkObj(bytes, source); break;
    case TargetFormat::Off: counts = detail::checkOff(bytes, source); break;
    case TargetFormat::Stl: counts = detail::checkAsciiStl(bytes, source); break;
    case TargetFormat::Ply: counts = detail::checkPly(bytes, source); break;
  }
  std::string withoutMaterials;  // OBJ with its mtllib lines turned into comments
  if (!counts.materialLibraryOffsets.empty()) {
    withoutMaterials.assign(bytes);
    for (std::size_t at : counts.materialLibraryOffsets) withoutMaterials[at] = '#';
    bytes = withoutMaterials;
  }
  PolygonCollector polygons = readThroughOpenMesh(bytes, format, counts.binary, source);
  // ASCII STL has no vertex list (OpenMesh merges equal corners), so only faces are compared.
  const bool pointsKnown = format != TargetFormat::Stl;
  if ((pointsKnown && polygons.points.size() != counts.points) ||
      polygons.n_faces() != counts.faces - counts.facesOpenMeshDrops)
    throw FileError(source, 0, "OpenMesh read " + std::to_string(polygons.points.size()) + " vertices and " +
                                   std::to_string(polygons.n_faces()) + " faces where the file holds " +
                                   std::to_string(counts.points) + " and " + std::to_string(counts.faces) +
                                   "; refusing it rather than guessing");
  TargetRead read = triangulate(std::move(polygons), counts.facesOpenMeshDrops, source);
  finishReport(read, source);
  return read;
}

TargetRead readTargetSurface(const std::filesystem::path& path) {
  const std::string name = path.string();
  const auto format = targetFormatOf(path);
  if (!format) throw FileError(name, 0, "unknown target format (expected .obj, .off, .stl or .ply)");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw FileError(name, 0, "is a directory, not a surface file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw FileError(name, 0, "cannot open");
  // One read of the known size into one buffer: a 1M-triangle binary STL is 50 MB.
  const std::streamoff size = in.tellg();
  if (size < 0) throw FileError(name, 0, "cannot read");
  std::string bytes;
  bytes.reserve(std::size_t(size));
  kernel::adviseHugePages(bytes.data(), bytes.capacity());  // 4 KiB page faults: ~0.1 s per 50 MB here
  bytes.resize(std::size_t(size));
  in.seekg(0);
  in.read(bytes.data(), size);
  if (in.gcount() != size) throw FileError(name, 0, "cannot read (the file changed while being read?)");
  return parseTargetSurface(bytes, *format, name);
}

}  // namespace hexforge::storage
