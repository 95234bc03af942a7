#pragma once
// SHA-256 through OpenSSL's libcrypto, for the checksum chain of events (event_digest.hpp)
// and the content addresses of blobs (blobs.hpp): one hasher in the code base.

#include <openssl/evp.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string_view>

#include "hexforge/kernel/blob.hpp"

namespace hexforge::storage {


class Sha256 {
 public:
  Sha256() : ctx_(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1) throw std::runtime_error("SHA-256 unavailable");
  }
  void bytes(const void* p, std::size_t n) { EVP_DigestUpdate(ctx_.get(), p, n); }
  void integer(std::int64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(std::uint64_t(v) >> (8 * i));
    bytes(b, 8);
  }
  // Length first: field boundaries cannot move without changing the digest.
  void text(std::string_view s) {
    integer(std::int64_t(s.size()));
    bytes(s.data(), s.size());
  }
  kernel::BlobDigest finish() {
    kernel::BlobDigest d{};
    unsigned int n = 0;
    EVP_DigestFinal_ex(ctx_.get(), d.data(), &n);
    return d;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx_;
};


}  // namespace hexforge::storage
