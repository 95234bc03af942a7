// The BLOB encodings of project files: bit-exact round trips, one encoding per value,
// and every damaged blob refused with a BlobError (never a crash or a huge allocation).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "hexforge/storage/blob_codec.hpp"
#include "test_operators.hpp"

namespace hexforge::storage::test {
namespace {

using kernel::Delta;

double randomDouble(std::mt19937& rng) {
  static const double special[] = {0.0, -0.0, 1.0, -1.5, std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(), 1e-300, 0.1};
  if (rng() % 4 == 0) return special[rng() % std::size(special)];
  return std::uniform_real_distribution<double>(-1e6, 1e6)(rng);
}

Vec3 randomVec(std::mt19937& rng) { return Vec3(randomDouble(rng), randomDouble(rng), randomDouble(rng)); }

std::uint32_t randomId(std::mt19937& rng) {
  switch (rng() % 3) {
    case 0: return rng() % 100;
    case 1: return rng() % 2000000;
    default: return std::uint32_t(rng() % 0xFFFFFFFFu);  // up to kNone - 1
  }
}

Delta randomDelta(std::mt19937& rng) {
  Delta d;
  d.firstVertex = rng() % 3 == 0 ? 0 : rng() % 5000000;
  d.firstHex = rng() % 3 == 0 ? 0 : rng() % 1000000;
  const int added = int(rng() % 20), moves = int(rng() % 6), kills = int(rng() % 6), born = int(rng() % 20);
  for (int i = 0; i < added; ++i) d.addedVertices.push_back(randomVec(rng));
  for (int i = 0; i < moves; ++i) d.moves.push_back({randomId(rng), randomVec(rng), randomVec(rng)});
  for (int i = 0; i < kills; ++i) d.killedHexes.push_back(randomId(rng));
  for (int i = 0; i < born; ++i) {
    HexVertices hv;
    for (auto& v : hv) v = rng() % 2 ? d.firstVertex + rng() % 30 : randomId(rng);
    d.bornHexes.push_back(hv);
    d.bornLive.push_back(std::uint8_t(rng() % 5 != 0));
  }
  // Document state edits in a third of them (groups: records and set edits).
  if (rng() % 3 == 0) {
    const int records = int(rng() % 4), edits = int(rng() % 30);
    for (int i = 0; i < records; ++i)
      d.records.push_back({.key = "group/" + std::to_string(rng() % 50),
                           .before = rng() % 2 ? "" : "faces\ninlet",
                           .after = std::string(rng() % 40, char('a' + rng() % 26))});
    for (int i = 0; i < edits; ++i)
      d.setEdits.push_back({.set = SetId(rng() % 2 ? rng() % 10 : randomId(rng)), .element = randomId(rng), .added = rng() % 2 == 0});
  }
  return d;
}

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

void expectBitExact(const Delta& a, const Delta& b) {
  EXPECT_EQ(a.firstVertex, b.firstVertex);
  EXPECT_EQ(a.firstHex, b.firstHex);
  ASSERT_EQ(a.addedVertices.size(), b.addedVertices.size());
  for (std::size_t i = 0; i < a.addedVertices.size(); ++i) EXPECT_TRUE(sameBits(a.addedVertices[i], b.addedVertices[i]));
  ASSERT_EQ(a.moves.size(), b.moves.size());
  for (std::size_t i = 0; i < a.moves.size(); ++i) {
    EXPECT_EQ(a.moves[i].vertex, b.moves[i].vertex);
    EXPECT_TRUE(sameBits(a.moves[i].from, b.moves[i].from));
    EXPECT_TRUE(sameBits(a.moves[i].to, b.moves[i].to));
  }
  EXPECT_EQ(a.killedHexes, b.killedHexes);
  EXPECT_EQ(a.bornHexes, b.bornHexes);
  EXPECT_EQ(a.bornLive, b.bornLive);
  EXPECT_EQ(a.records, b.records);
  EXPECT_EQ(a.setEdits, b.setEdits);
  EXPECT_TRUE(b.operations.empty());
}

TEST(BlobCodec, RandomDeltasRoundTripBitExactly) {
  std::mt19937 rng(20261215);
  for (int trial = 0; trial < 2000; ++trial) {
    const Delta d = randomDelta(rng);
    const std::string blob = encodeDelta(d);
    const Delta back = decodeDelta(blob);
    expectBitExact(d, back);
    EXPECT_EQ(encodeDelta(back), blob);  // one encoding per value
  }
}

TEST(BlobCodec, NegativeZeroAndInfinitiesKeepTheirBits) {
  Delta d;
  d.addedVertices.push_back(Vec3(-0.0, std::numeric_limits<double>::infinity(), std::nextafter(0.0, 1.0)));
  const Delta back = decodeDelta(encodeDelta(d));
  EXPECT_TRUE(std::signbit(back.addedVertices[0].x()));
  EXPECT_TRUE(sameBits(d.addedVertices[0], back.addedVertices[0]));
}

TEST(BlobCodec, OperationsAreNotPartOfTheDeltaBlob) {
  Delta d;
  d.bornHexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  d.bornLive.push_back(1);
  d.operations.push_back({"root", {}, {0}});
  EXPECT_TRUE(decodeDelta(encodeDelta(d)).operations.empty());
}

TEST(BlobCodec, EncodeRefusesAMalformedDelta) {
  Delta d;
  d.bornHexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  EXPECT_THROW(encodeDelta(d), std::invalid_argument);
}

TEST(BlobCodec, ASmallEditIsSmall) {
  // One extruded hex: 4 new vertices (96 bytes of coordinates), one hex of 4 old + 4 new
  // vertices in a 1M-vertex mesh.
  Delta d;
  d.firstVertex = 1030301;
  d.firstHex = 1000000;
  for (int k = 0; k < 4; ++k) d.addedVertices.push_back(Vec3(k, 2.5, 101.0));
  d.bornHexes.push_back({1020200, 1020201, 1020302, 1020301, 1030301, 1030302, 1030303, 1030304});
  d.bornLive.push_back(1);
  const std::size_t size = encodeDelta(d).size();
  EXPECT_LE(size, 96u + 30u) << size;
  RecordProperty("extrude_delta_bytes", int(size));
}

TEST(BlobCodec, EveryTruncationIsRefused) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const std::string blob = encodeDelta(randomDelta(rng));
    for (std::size_t n = 0; n < blob.size(); ++n) EXPECT_THROW(decodeDelta(blob.substr(0, n)), BlobError) << n;
    EXPECT_THROW(decodeDelta(blob + '\0'), BlobError);
  }
}

TEST(BlobCodec, GarbageIsRefusedOrCanonical) {
  std::mt19937 rng(99);
  int decoded = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::string blob;
    if (trial % 2) {
      // A valid blob with a few bytes changed.
      blob = encodeDelta(randomDelta(rng));
      for (int k = int(1 + rng() % 3); k > 0; --k) blob[rng() % blob.size()] = char(rng());
    } else {
      // Short noise of mostly small bytes, which decodes now and then.
      blob.resize(rng() % 24);
      for (auto& c : blob) c = char(rng() % 4 ? rng() % 3 : rng());
      if (!blob.empty()) blob[0] = char(kBlobFormat);
    }
    try {
      const Delta d = decodeDelta(blob);
      EXPECT_EQ(encodeDelta(d), blob);
      ++decoded;
    } catch (const BlobError&) {
    }
    try {
      EXPECT_EQ(encodeIds(decodeIds(blob)), blob);
    } catch (const BlobError&) {
    }
  }
  EXPECT_GT(decoded, 0);  // the generator does reach valid blobs
}

TEST(BlobCodec, MessagesNameTheProblem) {
  auto message = [](std::string_view blob) {
    try {
      decodeDelta(blob);
    } catch (const BlobError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(""), "delta blob: format: needs 1 bytes at offset 0, 0 remain");
  EXPECT_EQ(message("\x07"), "delta blob: unknown format 7 (this build reads formats 1 to 3)");
  // format 1, first vertex 0, added-vertex count 2^32-1 with nothing after it.
  EXPECT_EQ(message(std::string("\x01\x00\xff\xff\xff\xff\x0f", 7)),
            "delta blob: added vertex count 4294967295 exceeds remaining 0 bytes");
  // An overlong zero for the first vertex.
  EXPECT_EQ(message(std::string("\x01\x80\x00", 3)), "delta blob: first vertex: overlong varint at byte 2");
  Delta d;
  EXPECT_NE(message(encodeDelta(d) + "xy").find("2 trailing bytes"), std::string::npos);
  // Format 2 with an empty state section is not how a delta without state edits is written.
  std::string emptyState = encodeDelta(d) + std::string("\x00\x00", 2);
  emptyState[0] = char(kDeltaWithStateFormat);
  EXPECT_EQ(message(emptyState), "delta blob: an empty state section (written only when there are state edits)");
  {
    Delta withState;
    withState.setEdits.push_back({.set = 1, .element = 5, .added = true});
    EXPECT_NE(message(encodeDelta(withState) + "xy").find("2 trailing bytes"), std::string::npos);
    EXPECT_EQ(decodeDelta(encodeDelta(withState)), withState);
  }
  // Non-zero padding in the liveness bitset.
  d.bornHexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  d.bornLive.push_back(1);
  std::string blob = encodeDelta(d);
  blob.back() = char(0x03);
  EXPECT_NE(message(blob).find("padding bits"), std::string::npos);
}

TEST(BlobCodec, IdListsRoundTrip) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<HexId> ids(rng() % 40);
    for (auto& id : ids) id = randomId(rng);
    EXPECT_EQ(decodeIds(encodeIds(ids)), ids);
  }
  EXPECT_EQ(encodeIds({5}).size(), 3u);
  EXPECT_THROW(decodeIds(std::string("\x01\x05\x02", 3)), BlobError);
  // A step to kNone (0xFFFFFFFF) is not an element id.
  EXPECT_THROW(decodeIds(std::string("\x01\x01\xfe\xff\xff\xff\x1f", 7)), BlobError);
}

TEST(BlobCodec, CheckpointsRoundTrip) {
  Document doc(makeGrid(3, 2, 2));
  RandomEditor editor(5);
  for (int i = 0; i < 80; ++i) editor.edit(doc);
  ASSERT_GT(doc.dag().operationCount(), 10u);
  const std::string meshBlob = encodeMeshCheckpoint(doc.mesh());
  const std::string dagBlob = encodeDagCheckpoint(doc.dag());
  const kernel::Mesh mesh = decodeMeshCheckpoint(meshBlob);
  EXPECT_TRUE(mesh == doc.mesh());
  EXPECT_TRUE(decodeDagCheckpoint(dagBlob, mesh.hexCount()) == doc.dag());
  EXPECT_EQ(encodeMeshCheckpoint(mesh), meshBlob);
  for (std::size_t n = 0; n < meshBlob.size(); n += 7) EXPECT_THROW(decodeMeshCheckpoint(meshBlob.substr(0, n)), BlobError);
  for (std::size_t n = 0; n < dagBlob.size(); n += 3)
    EXPECT_THROW(decodeDagCheckpoint(dagBlob.substr(0, n), mesh.hexCount()), BlobError);
  // A DAG that does not fit the mesh is a BlobError too.
  EXPECT_THROW(decodeDagCheckpoint(dagBlob, mesh.hexCount() + 1), BlobError);
}

TEST(BlobCodec, CheckpointOfAnInvalidStateIsRefused) {
  // The unit cube's points and one hex that repeats a vertex, written field by field.
  const kernel::Mesh cube = kernel::Mesh::fromSoup(makeGrid(1, 1, 1));
  std::string blob(1, char(kBlobFormat));
  blob += char(cube.positions().size());
  for (const auto& p : cube.positions())
    for (int k = 0; k < 3; ++k) {
      const double x = p[k];
      char bytes[8];
      std::memcpy(bytes, &x, 8);
      blob.append(bytes, 8);
    }
  blob += char(1);                                       // one hex
  blob += std::string("\x00\x00\x02\x02\x02\x02\x02\x02", 8);  // 0 0 1 2 3 4 5 6 as zig-zag steps
  blob += char(1);                                       // live
  try {
    decodeMeshCheckpoint(blob);
    FAIL() << "accepted";
  } catch (const BlobError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh checkpoint: invalid state: "), std::string::npos) << e.what();
  }
  blob[blob.size() - 2] = char(0x7f);  // a step to a negative vertex id
  EXPECT_THROW(decodeMeshCheckpoint(blob), BlobError);
}

}  // namespace
}  // namespace hexforge::storage::test
