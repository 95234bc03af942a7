#include <algorithm>

#include "common/labels.hpp"
#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/mesh.hpp"
#include "common/refine_hexes.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

const OperatorDeclaration& FaceRefine::declaration() const {
  static const OperatorDeclaration d{
      .id = "core.face-refine",
      .label = "Face refine",
      .description =
          "Splits the hex behind each selected face into 6 hexes so that the face becomes 5 quads (one central, four "
          "lateral): the central quad is extruded a third of the way into the hex. This changes the singular "
          "structure locally. The other faces of the hex stay whole; on an interior face the neighbour gets 4 "
          "hanging vertices unless its side is selected too.",
      .accepts = kSelectFaces,
      .selectionRequired = true,
      .shortcut = "F",
  };
  return d;
}

OperatorResult FaceRefine::run(const OperatorInput& input, Transaction& tx) const {
  std::vector<FaceRef> faces = input.selection.faces;
  std::sort(faces.begin(), faces.end(),
            [](const FaceRef& a, const FaceRef& b) { return a.hex != b.hex ? a.hex < b.hex : a.face < b.face; });
  std::vector<RefineJob> jobs;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (i > 0 && faces[i].hex == faces[i - 1].hex) {
      const std::string what = faces[i] == faces[i - 1] ? "face " + faceName(faces[i]) + " is selected twice"
                                                        : "faces " + faceName(faces[i - 1]) + " and " +
                                                              faceName(faces[i]) + " belong to the same hex";
      throw KernelError("core.face-refine: " + what +
                        "; it refines one face per hex — select one face of each hex (refine the other face of a "
                        "child afterwards)");
    }
    jobs.push_back({faces[i].hex, &rotationTakingFace(kFaceRefineFace, faces[i].face)});
  }
  refineHexes(tx, input.progress, kFaceRefineTemplate, jobs, declaration().id);
  return {"Face-refine " + count(jobs.size(), "face", "faces")};
}

std::optional<WorkEstimate> FaceRefine::estimate(const OperatorInput& input, const Mesh& mesh) const {
  return refinementEstimate(mesh, input.selection.faces.size(), kFaceRefineTemplate);
}

}  // namespace hexforge::operators
