#pragma once
// Groups survive editing: at commit, a transaction that changed the mesh of a document
// with groups brings the groups along (docs/groups.md):
//  - a hex born from hexes (its DAG node's inputs: refinement, conforming, extrusion
//    from source hexes, a layer) joins every hex group one of them is in;
//  - a side-set face whose hex was replaced keeps its place: the new boundary faces of
//    the hexes made from it that lie on it join its side sets (a split face's sub-faces);
//  - a side-set face a new hex covers leaves its side sets, which move to the face the
//    new hex shows outwards (an extrusion's cap) when the transaction carries them
//    (Transaction::carryCoveredFaceGroups).
// Removed elements need nothing: members are read through liveMembers(), and undo
// restores a removed element with its groups.

#include "hexforge/kernel/transaction.hpp"

namespace hexforge::kernel {

void keepGroupsUpToDate(Transaction& tx, const Mesh& mesh, const DocumentState& state, const Delta& delta);

}  // namespace hexforge::kernel
