// libFuzzer target for the project BLOB decoders (blob_codec.hpp). Every input is tried
// as each kind of blob. A BlobError is the only acceptable way to reject one; any other
// exception, crash or sanitizer report is a bug. Whatever decodes must re-encode to the
// very same bytes (the decoders accept exactly one encoding per value).

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "hexforge/storage/blob_codec.hpp"

namespace {

template <class Decode, class Encode>
void roundTrip(const char* what, std::string_view blob, Decode&& decode, Encode&& encode) {
  std::string again;
  try {
    again = encode(decode(blob));
  } catch (const hexforge::storage::BlobError&) {
    return;
  }
  if (again != blob) {
    std::fprintf(stderr, "%s: encode(decode(blob)) differs from the blob (%zu vs %zu bytes)\n", what, again.size(),
                 blob.size());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexforge::storage;
  const std::string_view blob(reinterpret_cast<const char*>(data), size);
  roundTrip("delta", blob, [](std::string_view b) { return decodeDelta(b); }, encodeDelta);
  // Format 3 (blob references): a project that holds every digest, as triangle surfaces.
  const hexforge::kernel::BlobLookup anyDigest = [](const hexforge::kernel::BlobDigest& d) {
    auto blob = std::make_shared<hexforge::kernel::Blob>();
    blob->digest = d;
    blob->kind = "triangle-surface";
    return hexforge::kernel::BlobPtr(blob);
  };
  roundTrip("delta with blobs", blob, [&](std::string_view b) { return decodeDelta(b, anyDigest); }, encodeDelta);
  roundTrip("ids", blob, decodeIds, encodeIds);
  roundTrip("mesh checkpoint", blob, decodeMeshCheckpoint, encodeMeshCheckpoint);
  // A DAG checkpoint is decoded for a mesh of a given size; take the smallest that its
  // operations could fit (bounded, so the fuzzer does not allocate gigabytes).
  try {
    const auto ops = decodeDagOperations(blob);
    std::size_t hexes = 0;
    for (const auto& [event, op] : ops)
      for (auto h : op.outputs) hexes = std::max<std::size_t>(hexes, std::size_t(h) + 1);
    if (hexes <= size * 8 && encodeDagCheckpoint(decodeDagCheckpoint(blob, hexes)) != blob) {
      std::fprintf(stderr, "dag checkpoint: encode(decode(blob)) differs from the blob\n");
      std::abort();
    }
  } catch (const BlobError&) {
  }
  return 0;
}
