// formatMedit must write what parseMedit reads back bit for bit: coordinates, refs, order.

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "hexforge/storage/medit.hpp"
#include "test_support.hpp"

namespace hexforge::storage {
namespace {

void expectRoundTrip(const MeditMesh& m) {
  const MeditMesh back = parseMedit(formatMedit(m), "formatted");
  EXPECT_TRUE(identicalRecords(m, back));
  EXPECT_TRUE(back.skippedSections.empty());
  // Formatting is deterministic: the second generation is the same text.
  EXPECT_EQ(formatMedit(back), formatMedit(m));
}

TEST(MeditRoundTrip, EveryModel) {
  HEXFORGE_REQUIRE_MODELS();
  int models = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::modelsDir())) {
    if (entry.path().extension() != ".mesh") continue;
    SCOPED_TRACE(entry.path().filename().string());
    expectRoundTrip(readMedit(entry.path()));
    ++models;
  }
  EXPECT_GE(models, 12);
}

TEST(MeditRoundTrip, WritesTheDocumentedLayout) {
  MeditMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0.1, 1, 1}};
  m.vertexRefs = {0, 0, 0, 0, 0, 0, 0, -7};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  m.hexRefs = {3};
  EXPECT_EQ(formatMedit(m),
            "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n"
            "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0.1 1 1 -7\n"
            "Hexahedra\n1\n1 2 3 4 5 6 7 8 3\nEnd\n");
}

TEST(MeditRoundTrip, AwkwardDoubles) {
  using L = std::numeric_limits<double>;
  const double awkward[] = {1e-300,
                            -0.0,
                            0.0,
                            0.1 + 0.2,
                            L::denorm_min(),
                            -L::denorm_min(),
                            2.2250738585072009e-308,
                            L::min(),
                            L::max(),
                            L::lowest(),
                            1.0 / 3.0,
                            -1e300,
                            123456789012345680000.0,
                            L::epsilon(),
                            1 + L::epsilon(),
                            5e-324 * 3,
                            9007199254740993.0};
  MeditMesh m;
  for (double a : awkward) {
    m.vertices.push_back({a, -a, a * 0.5});
    m.vertexRefs.push_back(static_cast<std::int32_t>(m.vertices.size()));
  }
  for (std::uint32_t i = 0; i + 8 <= m.vertices.size(); ++i) {
    m.hexes.push_back({i, i + 1, i + 2, i + 3, i + 4, i + 5, i + 6, i + 7});
    m.hexRefs.push_back(i % 2 ? std::numeric_limits<std::int32_t>::min()
                              : std::numeric_limits<std::int32_t>::max());
  }
  expectRoundTrip(m);
  const MeditMesh back = parseMedit(formatMedit(m), "formatted");
  EXPECT_TRUE(std::signbit(back.vertices[1][0]));  // -0.0 survives
  EXPECT_EQ(back.vertices[4][0], L::denorm_min());
}

// Random bit patterns cover every exponent, subnormals included.
TEST(MeditRoundTrip, RandomMeshes) {
  std::mt19937_64 rng(20230717);
  for (int trial = 0; trial < 20; ++trial) {
    MeditMesh m;
    const std::uint32_t nv = 8 + static_cast<std::uint32_t>(rng() % 200);
    for (std::uint32_t i = 0; i < nv; ++i) {
      std::array<double, 3> x;
      for (double& c : x) {
        do {
          c = std::bit_cast<double>(rng());
        } while (!std::isfinite(c));
        if (rng() % 4 == 0)
          c = static_cast<double>(static_cast<std::int64_t>(rng() % 2001) - 1000) / 7.0;
      }
      m.vertices.push_back(x);
      m.vertexRefs.push_back(static_cast<std::int32_t>(rng()));
    }
    const std::uint32_t nh = static_cast<std::uint32_t>(rng() % 100);
    for (std::uint32_t h = 0; h < nh; ++h) {
      std::array<std::uint32_t, 8> hex;
      for (int j = 0; j < 8; ++j) {
        bool repeated;
        do {
          hex[j] = static_cast<std::uint32_t>(rng() % nv);
          repeated = false;
          for (int k = 0; k < j; ++k) repeated |= hex[k] == hex[j];
        } while (repeated);
      }
      m.hexes.push_back(hex);
      m.hexRefs.push_back(static_cast<std::int32_t>(rng()));
    }
    SCOPED_TRACE(trial);
    expectRoundTrip(m);
  }
}

TEST(MeditRoundTrip, EmptyMeshStaysEmpty) { expectRoundTrip(MeditMesh{}); }

}  // namespace
}  // namespace hexforge::storage
