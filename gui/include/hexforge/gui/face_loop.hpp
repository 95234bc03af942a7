#pragma once
// Face loops on a quad surface (Blender's Alt+click "select loop" in face mode): from a
// face and one of its edges, the loop is the strip of faces met by crossing that edge and
// then, in each face reached, the edge opposite the one it was entered by — both ways
// from the start face. It ends where it closes (back at the start face), at an edge that
// is not shared by exactly two surface faces (a non-manifold or open edge), or at a face
// it already holds (a loop that crosses itself). Qt-free, for the GUI and its tests.

#include <functional>
#include <utility>
#include <vector>

#include "hexforge/kernel/mesh.hpp"

namespace hexforge::gui {

struct FaceLoop {
  std::vector<kernel::FaceRef> faces;     // the start face, then one way, then the other
  std::vector<kernel::VertexId> vertices;  // of those faces, ascending
  bool closed = false;                     // it came back to the start face
};

// `surface`: which faces make the surface walked on (the shown quads with a clip); by
// default the boundary faces of live hexes. `start` must be such a face and hold the
// edge (a, b); otherwise the loop is empty.
FaceLoop faceLoop(const kernel::Mesh& mesh, kernel::FaceRef start, kernel::VertexId a, kernel::VertexId b,
                  const std::function<bool(kernel::FaceRef)>& surface = {});

}  // namespace hexforge::gui
