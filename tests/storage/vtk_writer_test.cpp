// Both VTK writers must produce files a reader takes back to the same points, cells and
// cell data. The readers here are deliberately minimal: they accept exactly the layout the
// format documents and fail on anything else.

#include <bit>
#include <charconv>
#include <sstream>

#include "hexforge/storage/vtk.hpp"
#include "test_support.hpp"
#include "vtk_test_mesh.hpp"

namespace hexforge::storage {
namespace {

double toDouble(const std::string& s) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) throw std::runtime_error("bad number " + s);
  return v;
}

std::uint32_t toIndex(const std::string& s) {
  std::uint32_t v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) throw std::runtime_error("bad index " + s);
  return v;
}

std::vector<std::string> tokens(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

VtkHexMesh readLegacy(const std::string& text) {
  const std::string header = "# vtk DataFile Version 4.2\n";
  EXPECT_EQ(text.substr(0, header.size()), header);
  std::istringstream lines(text);
  std::string line;
  for (int i = 0; i < 4; ++i) std::getline(lines, line);  // header, title, ASCII, DATASET
  EXPECT_EQ(line, "DATASET UNSTRUCTURED_GRID");
  std::string rest((std::istreambuf_iterator<char>(lines)), std::istreambuf_iterator<char>());
  const auto t = tokens(rest);
  std::size_t i = 0;
  auto next = [&]() -> const std::string& {
    if (i >= t.size()) throw std::runtime_error("legacy VTK ends early");
    return t[i++];
  };
  auto expect = [&](const std::string& word) {
    const std::string& got = next();
    if (got != word) throw std::runtime_error("expected " + word + ", got " + got);
  };

  VtkHexMesh m;
  expect("POINTS");
  const std::uint32_t np = toIndex(next());
  expect("double");
  for (std::uint32_t p = 0; p < np; ++p)
    m.points.push_back({toDouble(next()), toDouble(next()), toDouble(next())});
  expect("CELLS");
  const std::uint32_t nc = toIndex(next());
  EXPECT_EQ(toIndex(next()), 9 * nc);
  for (std::uint32_t c = 0; c < nc; ++c) {
    expect("8");
    std::array<std::uint32_t, 8> hex;
    for (auto& v : hex) v = toIndex(next());
    m.hexes.push_back(hex);
  }
  expect("CELL_TYPES");
  EXPECT_EQ(toIndex(next()), nc);
  for (std::uint32_t c = 0; c < nc; ++c) expect("12");
  if (i == t.size()) return m;
  expect("CELL_DATA");
  EXPECT_EQ(toIndex(next()), nc);
  while (i < t.size()) {
    expect("SCALARS");
    CellScalar s;
    s.name = next();
    expect("double");
    expect("1");
    expect("LOOKUP_TABLE");
    expect("default");
    for (std::uint32_t c = 0; c < nc; ++c) s.values.push_back(toDouble(next()));
    m.cellData.push_back(s);
  }
  return m;
}

// The text of the attribute `name` in the first tag starting at `from`.
std::string attribute(const std::string& xml, std::size_t from, const std::string& name) {
  const std::size_t close = xml.find('>', from);
  const std::size_t at = xml.find(" " + name + "=\"", from);
  if (at == std::string::npos || at > close) return {};
  const std::size_t b = at + name.size() + 3;
  return xml.substr(b, xml.find('"', b) - b);
}

std::vector<std::string> arrayTokens(const std::string& xml, std::size_t tag) {
  const std::size_t b = xml.find('>', tag) + 1;
  return tokens(xml.substr(b, xml.find("</DataArray>", b) - b));
}

std::size_t findArray(const std::string& xml, const std::string& name, std::size_t from = 0) {
  const std::size_t at = xml.find("<DataArray type=\"" + name, from);
  if (at == std::string::npos) throw std::runtime_error("no DataArray " + name);
  return at;
}

VtkHexMesh readVtu(const std::string& xml) {
  VtkHexMesh m;
  const std::size_t piece = xml.find("<Piece");
  const std::uint32_t np = toIndex(attribute(xml, piece, "NumberOfPoints"));
  const std::uint32_t nc = toIndex(attribute(xml, piece, "NumberOfCells"));

  const std::size_t points = findArray(xml, "Float64", xml.find("<Points>"));
  EXPECT_EQ(attribute(xml, points, "NumberOfComponents"), "3");
  EXPECT_EQ(attribute(xml, points, "format"), "ascii");
  const auto pt = arrayTokens(xml, points);
  EXPECT_EQ(pt.size(), 3u * np);
  for (std::size_t i = 0; i + 2 < pt.size(); i += 3)
    m.points.push_back({toDouble(pt[i]), toDouble(pt[i + 1]), toDouble(pt[i + 2])});

  const std::size_t cells = xml.find("<Cells>");
  const std::size_t conn = findArray(xml, "Int64", cells);
  EXPECT_EQ(attribute(xml, conn, "Name"), "connectivity");
  const auto ct = arrayTokens(xml, conn);
  const std::size_t offs = findArray(xml, "Int64", conn + 1);
  EXPECT_EQ(attribute(xml, offs, "Name"), "offsets");
  const auto ot = arrayTokens(xml, offs);
  const std::size_t types = findArray(xml, "UInt8", offs + 1);
  EXPECT_EQ(attribute(xml, types, "Name"), "types");
  const auto tt = arrayTokens(xml, types);
  EXPECT_EQ(ot.size(), nc);
  EXPECT_EQ(tt.size(), nc);
  EXPECT_EQ(ct.size(), 8u * nc);
  for (std::uint32_t c = 0; c < nc && 8 * c + 7 < ct.size(); ++c) {
    EXPECT_EQ(toIndex(ot[c]), 8 * (c + 1));
    EXPECT_EQ(tt[c], "12");
    std::array<std::uint32_t, 8> hex;
    for (int j = 0; j < 8; ++j) hex[j] = toIndex(ct[8 * c + j]);
    m.hexes.push_back(hex);
  }

  const std::size_t cellData = xml.find("<CellData");
  if (cellData == std::string::npos) return m;
  const std::size_t end = xml.find("</CellData>");
  for (std::size_t a = xml.find("<DataArray", cellData); a < end;
       a = xml.find("<DataArray", a + 1)) {
    EXPECT_EQ(attribute(xml, a, "type"), "Float64");
    CellScalar s;
    s.name = attribute(xml, a, "Name");
    for (const auto& v : arrayTokens(xml, a)) s.values.push_back(toDouble(v));
    m.cellData.push_back(s);
  }
  return m;
}

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void expectSame(const VtkHexMesh& got, const VtkHexMesh& want) {
  ASSERT_EQ(got.points.size(), want.points.size());
  for (std::size_t i = 0; i < want.points.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(sameBits(got.points[i][k], want.points[i][k])) << i;
  EXPECT_EQ(got.hexes, want.hexes);
  ASSERT_EQ(got.cellData.size(), want.cellData.size());
  for (std::size_t a = 0; a < want.cellData.size(); ++a) {
    EXPECT_EQ(got.cellData[a].name, want.cellData[a].name);
    ASSERT_EQ(got.cellData[a].values.size(), want.cellData[a].values.size());
    for (std::size_t i = 0; i < want.cellData[a].values.size(); ++i)
      EXPECT_TRUE(sameBits(got.cellData[a].values[i], want.cellData[a].values[i]));
  }
}

TEST(VtkLegacy, ReadsBackExactly) {
  expectSame(readLegacy(formatVtkLegacy(test::twoHexes())), test::twoHexes());
}

TEST(VtkLegacy, WithoutCellData) {
  VtkHexMesh m = test::twoHexes();
  m.cellData.clear();
  const std::string text = formatVtkLegacy(m);
  EXPECT_EQ(text.find("CELL_DATA"), std::string::npos);
  expectSame(readLegacy(text), m);
}

TEST(VtkLegacy, NamesWithBlanksAreEncodedAsVtkDoes) {
  VtkHexMesh m = test::twoHexes();
  m.cellData[0].name = "min angle %";
  EXPECT_NE(formatVtkLegacy(m).find("SCALARS min%20angle%20%25 double 1\n"), std::string::npos);
}

TEST(Vtu, ReadsBackExactly) { expectSame(readVtu(formatVtu(test::twoHexes())), test::twoHexes()); }

TEST(Vtu, NamesAreXmlEscaped) {
  VtkHexMesh m = test::twoHexes();
  m.cellData[1].name = "a<b & \"c\"";
  const std::string xml = formatVtu(m);
  EXPECT_NE(xml.find("Name=\"a&lt;b &amp; &quot;c&quot;\""), std::string::npos);
}

TEST(Vtu, EmptyMesh) {
  const VtkHexMesh empty;
  const VtkHexMesh back = readVtu(formatVtu(empty));
  EXPECT_TRUE(back.points.empty());
  EXPECT_TRUE(back.hexes.empty());
  EXPECT_TRUE(readLegacy(formatVtkLegacy(empty)).hexes.empty());
}

TEST(VtkWriters, RejectInconsistentMeshes) {
  VtkHexMesh m = test::twoHexes();
  m.cellData[0].values.pop_back();
  EXPECT_THROW(formatVtu(m), std::invalid_argument);
  EXPECT_THROW(formatVtkLegacy(m), std::invalid_argument);
  m = test::twoHexes();
  m.hexes[1][3] = 12;
  EXPECT_THROW(formatVtu(m), std::invalid_argument);
}

}  // namespace
}  // namespace hexforge::storage
