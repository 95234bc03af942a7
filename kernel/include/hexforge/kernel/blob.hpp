#pragma once
// Large immutable payloads of the document state (a target surface's triangles): held
// once in memory however many events and states refer to them, and stored once in a
// project, content-addressed (DESIGN.md, "Document state beyond the mesh").
//
// The kernel treats a blob's digest as its identity and never computes it: the host that
// reads the payload makes the blob (storage/blobs.hpp hashes it, SHA-256), and the
// project checks every stored blob against its digest when it reads it. So the kernel
// stays free of hashing code and the rule "same bytes, same digest" has one owner.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace hexforge::kernel {

using BlobDigest = std::array<std::uint8_t, 32>;

struct Blob {
  BlobDigest digest{};
  std::string kind;   // what the bytes encode: "triangle-surface" (triangle_surface.hpp)
  std::string bytes;
};
using BlobPtr = std::shared_ptr<const Blob>;

// A delta's reference to a blob it brings into the state; equal when the digests are.
struct BlobRef {
  BlobPtr blob;
  const BlobDigest& digest() const { return blob->digest; }
  friend bool operator==(const BlobRef& a, const BlobRef& b) { return a.blob->digest == b.blob->digest; }
};

// Finds a blob by digest (a project's blob table); nullptr when it has none.
using BlobLookup = std::function<BlobPtr(const BlobDigest&)>;

std::string toHex(const BlobDigest& digest);  // 64 lower-case hex digits
// False when `text` is not exactly 64 hex digits.
bool parseDigest(std::string_view text, BlobDigest& out);

}  // namespace hexforge::kernel
