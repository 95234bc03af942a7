#pragma once
// The `kind` column of head_moves. Stored strings are part of the file format, so they
// are spelled here rather than taken from kernel::toString (a display name).

#include <stdexcept>
#include <string_view>

#include "hexforge/kernel/document.hpp"

namespace hexforge::storage::headmove {

inline constexpr const char* kApplied = "applied";
inline constexpr const char* kUndone = "undone";
inline constexpr const char* kRedone = "redone";
inline constexpr const char* kCheckedOut = "checked-out";
// Written by Project::create: the head of the document it was given, and one move per
// branch point so that redo follows the same children after reopening.
inline constexpr const char* kCreated = "created";

inline const char* of(kernel::ChangeKind kind) {
  switch (kind) {
    case kernel::ChangeKind::Applied: return kApplied;
    case kernel::ChangeKind::Undone: return kUndone;
    case kernel::ChangeKind::Redone: return kRedone;
    case kernel::ChangeKind::CheckedOut: return kCheckedOut;
    case kernel::ChangeKind::Previewed:
    case kernel::ChangeKind::PreviewReverted: break;  // never written: willCommit never sees a preview
  }
  throw std::logic_error("a preview has no head move");
}

inline bool known(std::string_view kind) {
  return kind == kApplied || kind == kUndone || kind == kRedone || kind == kCheckedOut || kind == kCreated;
}

}  // namespace hexforge::storage::headmove
