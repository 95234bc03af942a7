#include "hexforge/storage/blobs.hpp"

#include "hexforge/storage/file_error.hpp"
#include "hexforge/storage/target_surface.hpp"
#include "sha256.hpp"

namespace hexforge::storage {

kernel::BlobDigest blobDigest(std::string_view kind, std::string_view bytes) {
  Sha256 h;
  h.bytes("hexforge-blob-1", 15);
  h.text(kind);
  h.text(bytes);
  return h.finish();
}

kernel::BlobPtr makeBlob(std::string kind, std::string bytes) {
  auto blob = std::make_shared<kernel::Blob>();
  blob->digest = blobDigest(kind, bytes);
  blob->kind = std::move(kind);
  blob->bytes = std::move(bytes);
  return blob;
}

kernel::BlobPtr triangleSurfaceBlob(const kernel::TriangleSurface& surface) {
  return makeBlob(std::string(kernel::kTriangleSurfaceBlobKind), kernel::encodeTriangleSurface(surface));
}

kernel::BlobPtr readFileForParameter(std::string_view kind, const std::filesystem::path& path,
                                     std::vector<std::string>* notes) {
  if (kind == kernel::kTriangleSurfaceBlobKind) {
    TargetRead read = readTargetSurface(path);
    if (notes)
      for (std::string& n : read.report.notes) notes->push_back(path.filename().string() + ": " + n);
    return triangleSurfaceBlob(read.surface);
  }
  throw FileError(path.string(), 0, "this build cannot read files of kind '" + std::string(kind) + "'");
}

kernel::OperatorFiles readOperatorFiles(const kernel::OperatorDeclaration& declaration,
                                        const kernel::Parameters& parameters, const std::filesystem::path& base,
                                        std::vector<std::string>* notes) {
  kernel::OperatorFiles files;
  for (const kernel::NamedFile& f : kernel::namedFiles(declaration, parameters)) {
    const std::filesystem::path path(f.name);
    files.emplace_back(f.parameter, readFileForParameter(f.kind, path.is_absolute() ? path : base / path, notes));
  }
  return files;
}

}  // namespace hexforge::storage
