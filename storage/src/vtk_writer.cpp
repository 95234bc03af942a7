// VTK export, legacy and XML, both ASCII so the files diff and survive any reader's
// endianness assumptions. Numbers are shortest round-trip, like the MEDIT writer.

#include <stdexcept>
#include <string>

#include "hexforge/storage/vtk.hpp"
#include "text_buffer.hpp"

namespace hexforge::storage {

namespace {

using namespace detail;

constexpr std::size_t kPointChars = 3 * (kMaxDoubleChars + 1);
constexpr std::size_t kCellChars = 9 * (kMaxIntegerChars + 1);
constexpr int kVtkHexahedron = 12;

// Bad input here is a caller's bug, not a user's file, so it is a logic error.
void checkMesh(const VtkHexMesh& mesh) {
  for (const auto& hex : mesh.hexes)
    for (std::uint32_t v : hex)
      if (v >= mesh.points.size())
        throw std::invalid_argument("VTK export: hex vertex " + std::to_string(v) +
                                    " out of range 0.." + std::to_string(mesh.points.size()));
  for (const auto& data : mesh.cellData) {
    if (data.values.size() != mesh.hexes.size())
      throw std::invalid_argument("VTK export: cell data '" + data.name + "' has " +
                                  std::to_string(data.values.size()) + " values for " +
                                  std::to_string(mesh.hexes.size()) + " cells");
    if (data.name.empty()) throw std::invalid_argument("VTK export: cell data without a name");
  }
  for (const auto& data : mesh.pointData) {
    if (data.values.size() != mesh.points.size())
      throw std::invalid_argument("VTK export: point data '" + data.name + "' has " +
                                  std::to_string(data.values.size()) + " values for " +
                                  std::to_string(mesh.points.size()) + " points");
    if (data.name.empty()) throw std::invalid_argument("VTK export: point data without a name");
  }
}

// An upper bound of the records' text for either format (names and tags come on top).
std::size_t recordsBound(const VtkHexMesh& mesh) {
  const std::size_t indexChars = decimalDigits(mesh.points.size());
  std::size_t names = 0;
  for (const auto& data : mesh.cellData) names += 3 * data.name.size() + 128;
  for (const auto& data : mesh.pointData) names += 3 * data.name.size() + 128;
  return mesh.points.size() * kPointChars + mesh.hexes.size() * (9 * (indexChars + 1) + 8) +
         mesh.cellData.size() * mesh.hexes.size() * (kMaxDoubleChars + 1) +
         mesh.pointData.size() * mesh.points.size() * (kMaxDoubleChars + 1) + names + 1024;
}

void appendPoints(TextBuffer& out, const VtkHexMesh& mesh) {
  for (const auto& x : mesh.points) {
    char* p = out.reserve(kPointChars);
    p = writeDouble(p, x[0]);
    *p++ = ' ';
    p = writeDouble(p, x[1]);
    *p++ = ' ';
    p = writeDouble(p, x[2]);
    *p++ = '\n';
    out.commit(p);
  }
}

void appendValues(TextBuffer& out, const CellScalar& data) {
  const bool integer = data.type != VtkScalarType::Float64;
  for (double v : data.values) {
    char* p = out.reserve(kMaxDoubleChars + 1);
    p = integer ? writeInteger(p, static_cast<std::int64_t>(v)) : writeDouble(p, v);
    *p++ = '\n';
    out.commit(p);
  }
}

const char* legacyType(VtkScalarType type) {
  switch (type) {
    case VtkScalarType::UInt8: return "unsigned_char";
    case VtkScalarType::Int8: return "char";
    case VtkScalarType::Float64: break;
  }
  return "double";
}

const char* xmlType(VtkScalarType type) {
  switch (type) {
    case VtkScalarType::UInt8: return "UInt8";
    case VtkScalarType::Int8: return "Int8";
    case VtkScalarType::Float64: break;
  }
  return "Float64";
}

// Legacy files separate tokens by whitespace, so names are written the way VTK's own reader
// decodes them: %XX for blanks, '%' and anything unprintable.
std::string legacyName(const std::string& name) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : name) {
    if (c > 0x20 && c < 0x7f && c != '%') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

std::string xmlAttribute(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string formatVtkLegacy(const VtkHexMesh& mesh) {
  checkMesh(mesh);
  TextBuffer out(recordsBound(mesh));
  const std::size_t n = mesh.hexes.size();
  out.append(
      "# vtk DataFile Version 4.2\nHexforge hexahedral mesh\nASCII\n"
      "DATASET UNSTRUCTURED_GRID\nPOINTS ");
  out.append(std::to_string(mesh.points.size()) + " double\n");
  appendPoints(out, mesh);

  out.append("CELLS " + std::to_string(n) + ' ' + std::to_string(9 * n) + '\n');
  for (const auto& hex : mesh.hexes) {
    char* p = out.reserve(kCellChars);
    *p++ = '8';
    for (std::uint32_t v : hex) {
      *p++ = ' ';
      p = writeInteger(p, v);
    }
    *p++ = '\n';
    out.commit(p);
  }
  out.append("CELL_TYPES " + std::to_string(n) + '\n');
  const std::string type = std::to_string(kVtkHexahedron) + '\n';
  for (std::size_t i = 0; i < n; ++i) out.append(type);

  if (!mesh.cellData.empty()) {
    out.append("CELL_DATA " + std::to_string(n) + '\n');
    for (const auto& data : mesh.cellData) {
      out.append("SCALARS " + legacyName(data.name) + " " + legacyType(data.type) + " 1\nLOOKUP_TABLE default\n");
      appendValues(out, data);
    }
  }
  if (!mesh.pointData.empty()) {
    out.append("POINT_DATA " + std::to_string(mesh.points.size()) + '\n');
    for (const auto& data : mesh.pointData) {
      out.append("SCALARS " + legacyName(data.name) + " " + legacyType(data.type) + " 1\nLOOKUP_TABLE default\n");
      appendValues(out, data);
    }
  }
  return std::move(out).take();
}

std::string formatVtu(const VtkHexMesh& mesh) {
  checkMesh(mesh);
  // Offsets (up to 11 digits) and types come on top of the legacy layout's records.
  TextBuffer out(recordsBound(mesh) +
                 mesh.hexes.size() * (decimalDigits(8 * mesh.hexes.size()) + 4));
  const std::size_t n = mesh.hexes.size();
  out.append(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"");
  out.append(std::to_string(mesh.points.size()) + "\" NumberOfCells=\"" + std::to_string(n) +
             "\">\n");

  out.append(
      "      <Points>\n"
      "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  appendPoints(out, mesh);
  out.append("        </DataArray>\n      </Points>\n");

  out.append(
      "      <Cells>\n"
      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const auto& hex : mesh.hexes) {
    char* p = out.reserve(kCellChars);
    for (std::uint32_t v : hex) {
      p = writeInteger(p, v);
      *p++ = ' ';
    }
    p[-1] = '\n';
    out.commit(p);
  }
  out.append(
      "        </DataArray>\n"
      "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t i = 1; i <= n; ++i) out.appendLine(8 * std::uint64_t{i});
  out.append(
      "        </DataArray>\n"
      "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  const std::string type = std::to_string(kVtkHexahedron) + '\n';
  for (std::size_t i = 0; i < n; ++i) out.append(type);
  out.append("        </DataArray>\n      </Cells>\n");

  if (!mesh.cellData.empty()) {
    out.append("      <CellData Scalars=\"" + xmlAttribute(mesh.cellData.front().name) + "\">\n");
    for (const auto& data : mesh.cellData) {
      out.append(std::string("        <DataArray type=\"") + xmlType(data.type) + "\" Name=\"" +
                 xmlAttribute(data.name) + "\" format=\"ascii\">\n");
      appendValues(out, data);
      out.append("        </DataArray>\n");
    }
    out.append("      </CellData>\n");
  }
  if (!mesh.pointData.empty()) {
    out.append("      <PointData>\n");
    for (const auto& data : mesh.pointData) {
      out.append(std::string("        <DataArray type=\"") + xmlType(data.type) + "\" Name=\"" +
                 xmlAttribute(data.name) + "\" format=\"ascii\">\n");
      appendValues(out, data);
      out.append("        </DataArray>\n");
    }
    out.append("      </PointData>\n");
  }
  out.append("    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  return std::move(out).take();
}

}  // namespace hexforge::storage
