#pragma once
// The operator SDK: what a plugin implements. An operator declares itself (namespaced id,
// typed parameters with defaults and ranges, the selection it needs) so that the GUI and
// the CLI can build controls and help from the declaration alone, and runs inside one
// kernel transaction that it may not outlive.

#include <optional>
#include <string>
#include <vector>

#include "hexforge/kernel/blob.hpp"
#include "hexforge/kernel/parameters.hpp"
#include "hexforge/kernel/progress.hpp"
#include "hexforge/kernel/transaction.hpp"

namespace hexforge::kernel {

class Dag;
class DocumentState;

enum class ParamType { Bool, Int, Real, String, Vec3 };

struct ParamDeclaration {
  std::string name;  // identifier used in journals and on the command line
  ParamType type = ParamType::Real;
  ParamValue defaultValue;             // must hold `type`
  std::optional<double> min, max;      // inclusive, for Int and Real, and each component of a Vec3
  std::vector<std::string> choices;    // non-empty: a String parameter is one of these
  std::string help;
  // Non-empty: a String parameter naming a file the host reads for the operator into a
  // blob of this kind (kTriangleSurfaceBlobKind), handed over in OperatorInput::files.
  // The event keeps the name as given; the blob comes with its delta, so the project
  // needs the file no more.
  std::string fileKind;
};

// What an operator works on. Flags: an operator may accept several kinds.
enum SelectionKind : unsigned {
  kSelectNothing = 0,
  kSelectHexes = 1u << 0,
  kSelectBoundaryFaces = 1u << 1,  // faces of live hexes on the boundary
  kSelectFaces = 1u << 2,          // any face of a live hex, interior ones too
  kSelectEdges = 1u << 3,
  kSelectVertices = 1u << 4,
};

// "hexes", "boundary faces", … joined with " or ", for messages and help.
std::string describeSelectionKinds(unsigned kinds);

struct OperatorDeclaration {
  std::string id;           // namespaced: "core.refine3", "acme.twist"
  std::string label;        // "Refine 3×3×3"
  std::string description;  // one paragraph for help and tooltips
  std::vector<ParamDeclaration> parameters;
  unsigned accepts = kSelectNothing;  // SelectionKind flags
  bool selectionRequired = false;
  // The operator may accept inverted elements for a run by calling
  // Transaction::allowInvertedElements() (free projection; a transform told
  // allow-inverted=true); only such a run's event records it.
  bool mayInvertElements = false;
  // The key the GUI binds to it by default ("E", "Ctrl+0", Qt's key-sequence text); empty:
  // none. Two operators claiming one key: the GUI binds the first by id and says so.
  std::string shortcut;
};

using OperatorFiles = std::vector<std::pair<std::string, BlobPtr>>;  // parameter name → file
inline const OperatorFiles kNoOperatorFiles{};

struct OperatorInput {
  const Parameters& parameters;  // complete: defaults filled in, ranges checked
  const Selection& selection;    // only the kinds the operator accepts
  const Dag& dag;                // the DAG of the state being edited
  const Progress& progress;
  const DocumentState& state;    // groups and the rest of the state beyond the mesh
  // The files of the parameters that declare a fileKind, read by the host, by parameter
  // name (a host that could not read one refused before the operator ran).
  const OperatorFiles& files = kNoOperatorFiles;
  BlobPtr file(std::string_view parameter) const;  // nullptr when not given
};

struct OperatorResult {
  std::string label;  // human-readable event label: "Extrude 3 faces", "Refine 12 hexes 3×3×3"
};

// What running an operator will roughly make, known before it runs: the GUI decides by it
// whether to run on the worker and asks before a big growth; the CLI refuses above a limit
// unless told to go on. Upper bounds where exact figures are not known cheaply.
struct WorkEstimate {
  std::size_t newHexes = 0;     // hexes the operator creates
  std::size_t newVertices = 0;  // vertices it creates
  std::size_t liveHexesAfter = 0;
  // Heap the result needs on top of the mesh before it: the new elements with their
  // adjacency, the event's delta and DAG nodes.
  std::size_t bytes() const { return newHexes * kBytesPerNewHex + newVertices * kBytesPerNewVertex; }
  static constexpr std::size_t kBytesPerNewHex = 160;   // arrays, delta, DAG, a parent's share
  static constexpr std::size_t kBytesPerNewVertex = 56;  // position twice (mesh, delta), star head
};

class Operator {
 public:
  virtual ~Operator() = default;
  virtual const OperatorDeclaration& declaration() const = 0;
  // Makes its changes through `tx` (mesh and DAG); throws KernelError (or anything) to
  // refuse, with a message that says why and what to do instead.
  virtual OperatorResult run(const OperatorInput& input, Transaction& tx) const = 0;
  // What run() would make on `mesh` (the head state), cheaply; nullopt when the operator
  // cannot tell before running (its cost then counts as unknown, i.e. possibly large).
  virtual std::optional<WorkEstimate> estimate(const OperatorInput& input, const Mesh& mesh) const;
};

// The file parameters (those with a fileKind) that `parameters` set to a file name, in
// declaration order: what a host must read before the run (OperatorInput::files).
struct NamedFile {
  std::string parameter, kind, name;
};
std::vector<NamedFile> namedFiles(const OperatorDeclaration& declaration, const Parameters& parameters);

// Checks `given` against the declaration: unknown names, wrong types, out-of-range
// values are errors (KernelError naming the parameter); missing ones get their
// defaults. Integers are accepted for Real parameters.
Parameters completeParameters(const OperatorDeclaration& declaration, const Parameters& given);

// Checks that `selection` has only kinds the operator accepts, is non-empty when required
// and names live elements (faces: boundary faces of live hexes) of `mesh`.
void validateSelection(const OperatorDeclaration& declaration, const Selection& selection, const Mesh& mesh);

// What of `selection` still names something in `mesh` after a change (a preview, an
// undo, a checkout): live hexes and vertices, existing edges, faces of live hexes that
// are still on the boundary if they were (`boundaryFaces`). Order kept.
Selection liveSubset(const Selection& selection, const Mesh& mesh, bool boundaryFaces = true);

}  // namespace hexforge::kernel
