#pragma once
// The sessions offered when the window starts (and by File → Recent sessions…): the
// named projects of File → Open recent and the unnamed projects in
// Session::unnamedFolder(), newest first, each with its name, time, event count, head
// and — when known — its hex count and a thumbnail.
//
// Listing must be quick whatever the projects' sizes, so it reads only each file's event
// rows (Project::readHistory: no lock, no write permission, nothing left beside the
// file). The hex count and the thumbnail (the whole mesh from the iso view) come from a
// summary the window records when it leaves a project (closing, opening another); a state never changes, so a summary taken
// at head H stays true as long as the project's head is H and it has the same events.
// A project without such a summary (an unnamed one after a crash, one edited by the CLI)
// can be completed by reading it (completeFromFile), which the start dialog does after it
// is shown, for files small enough.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include <QDateTime>
#include <QImage>
#include <QString>

#include "hexforge/kernel/history.hpp"

namespace hexforge::gui {

class Scene;
struct RenderStyle;

struct RecentSession {
  std::filesystem::path path;
  QString name;  // the file's name, or "Unnamed project"
  bool unnamed = false;
  QDateTime modified;  // last write of the file or its journal (WAL)
  std::size_t events = 0;
  kernel::EventId head = kernel::kNone;
  QString headLabel;
  std::optional<std::int64_t> hexes;  // of head; unknown until recorded or read
  QImage thumbnail;                   // of head; null when unknown
};

inline constexpr int kThumbnailWidth = 160, kThumbnailHeight = 120;

// At most `limit` sessions, newest first, without `exclude` (the project open here), files
// that cannot be read, and unnamed unit cubes nobody edited (another window's fresh start).
std::vector<RecentSession> listRecentSessions(std::size_t limit, const std::filesystem::path& exclude = {});

// Remembers the head of `path` as the window leaves it (thumbnail scaled to fit
// kThumbnailWidth × kThumbnailHeight), and forgets the summaries of projects that no
// longer exist. Failing to write the cache is not an error: it only costs the next start
// a thumbnail.
void recordSessionSummary(const std::filesystem::path& path, const kernel::History& history, std::int64_t hexes,
                          const QImage& thumbnail);

// The whole scene from the iso view, fitted, at thumbnail size (the offscreen renderer:
// needs a GUI application with OpenGL). The same picture whether the window recorded it
// or the dialog read the file.
QImage renderThumbnail(Scene& scene, const RenderStyle& style);

// Reads the project (Project::openForReading) for its hex count and renders a thumbnail
// of head (needs a GUI application with OpenGL). Returns false, changing nothing, for a
// file larger than `maxBytes` (with its journal) or one that cannot be read.
bool completeFromFile(RecentSession& session, std::uintmax_t maxBytes);

}  // namespace hexforge::gui
