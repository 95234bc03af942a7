#pragma once
// Blobs (kernel/blob.hpp) are made here: their content address is SHA-256 over their kind
// and bytes, so equal payloads are one blob in memory and one row in a project. And the
// files of file parameters (ParamDeclaration::fileKind) are read here into blobs, for
// every host alike (the CLI's apply, journals, the GUI).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "hexforge/kernel/blob.hpp"
#include "hexforge/kernel/operator.hpp"
#include "hexforge/kernel/triangle_surface.hpp"

namespace hexforge::storage {

kernel::BlobDigest blobDigest(std::string_view kind, std::string_view bytes);
kernel::BlobPtr makeBlob(std::string kind, std::string bytes);
kernel::BlobPtr triangleSurfaceBlob(const kernel::TriangleSurface& surface);

// Reads `path` as a file of `kind` (kTriangleSurfaceBlobKind: a target surface, OBJ, OFF,
// STL or PLY). FileError naming the file and the problem; `notes` (optional) gets what
// the reader noticed but accepted (holes, non-manifold edges, …), one sentence each.
kernel::BlobPtr readFileForParameter(std::string_view kind, const std::filesystem::path& path,
                                     std::vector<std::string>* notes = nullptr);

// The blobs for every file parameter of `declaration` set in `parameters` (a non-empty
// string), read relative to `base`, as Document::apply takes them (ApplyOptions::files).
kernel::OperatorFiles readOperatorFiles(const kernel::OperatorDeclaration& declaration,
                                        const kernel::Parameters& parameters, const std::filesystem::path& base,
                                        std::vector<std::string>* notes = nullptr);

}  // namespace hexforge::storage
