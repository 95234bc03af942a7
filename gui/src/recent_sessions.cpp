#include "hexforge/gui/recent_sessions.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <system_error>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QSettings>
#include <QStandardPaths>
#include <QStringList>

#include "hexforge/gui/camera.hpp"
#include "hexforge/gui/mesh_renderer.hpp"
#include "hexforge/gui/offscreen_render.hpp"
#include "hexforge/gui/scene.hpp"
#include "hexforge/gui/session.hpp"
#include "hexforge/storage/project.hpp"

namespace hexforge::gui {

namespace fs = std::filesystem;

namespace {

// The summaries live in the per-user cache: losing them costs thumbnails, nothing else.
QString cacheFolder() {
  return QStandardPaths::writableLocation(QStandardPaths::GenericCacheLocation) + "/hexforge/sessions";
}

QString keyOf(const fs::path& path) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  return QString::fromLatin1(
      QCryptographicHash::hash(QByteArray::fromStdString((ec ? path : absolute).string()), QCryptographicHash::Sha1).toHex());
}

// Last write of the project or of its WAL (where the newest events are until it is
// folded in).
std::optional<fs::file_time_type> modifiedTime(const fs::path& path) {
  std::error_code ec;
  auto t = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  const auto wal = fs::last_write_time(path.string() + "-wal", ec);
  if (!ec) t = std::max(t, wal);
  return t;
}

QDateTime toDateTime(fs::file_time_type t) {
  const auto system = std::chrono::time_point_cast<std::chrono::milliseconds>(
      t - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
  return QDateTime::fromMSecsSinceEpoch(system.time_since_epoch().count());
}

std::uintmax_t bytesOf(const fs::path& path) {
  std::uintmax_t total = 0;
  std::error_code ec;
  for (const fs::path& p : {path, fs::path(path.string() + "-wal")}) {
    const auto size = fs::file_size(p, ec);
    if (!ec) total += size;
  }
  return total;
}

QImage scaledThumbnail(const QImage& image) {
  if (image.isNull()) return {};
  return image.scaled(kThumbnailWidth, kThumbnailHeight, Qt::KeepAspectRatio, Qt::SmoothTransformation);
}

}  // namespace

std::vector<RecentSession> listRecentSessions(std::size_t limit, const fs::path& exclude) {
  // Candidates: named projects the window opened or saved, and every unnamed project.
  std::vector<std::pair<fs::file_time_type, fs::path>> candidates;
  std::set<fs::path> seen;  // canonical paths: a file named twice (recent and unnamed) is listed once
  std::error_code ec;
  if (!exclude.empty()) seen.insert(fs::weakly_canonical(exclude, ec));
  auto consider = [&](const fs::path& p) {
    const fs::path canonical = fs::weakly_canonical(p, ec);
    if (ec || !seen.insert(canonical).second) return;
    if (const auto t = modifiedTime(p)) candidates.emplace_back(*t, p);
  };
  const QSettings settings("hexforge", "hexforge");
  for (const QString& p : settings.value("recent").toStringList())
    if (p.endsWith(storage::kProjectExtension)) consider(p.toStdString());
  const fs::path unnamed = Session::unnamedFolder();
  for (fs::directory_iterator it(unnamed, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == storage::kProjectExtension) consider(it->path());
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first > b.first; });

  const QSettings cache(cacheFolder() + "/sessions.ini", QSettings::IniFormat);
  std::vector<RecentSession> out;
  for (const auto& [time, path] : candidates) {
    if (out.size() >= limit) break;
    RecentSession s;
    s.path = path;
    s.modified = toDateTime(time);
    s.unnamed = fs::equivalent(path.parent_path(), unnamed, ec);
    try {
      const auto info = storage::Project::readHistory(path);
      const auto& h = info.history;
      // Another window's fresh start, or one left by a crash before anything was done.
      if (s.unnamed && h.size() == 1 && h.event(0).label == "Unit cube" && info.bookmarks.empty()) continue;
      s.events = h.size();
      s.head = h.head();
      s.headLabel = QString::fromStdString(h.event(h.head()).label);
    } catch (const std::exception&) {
      continue;  // not a project we can read (damaged, newer schema, being created)
    }
    s.name = s.unnamed ? QObject::tr("Unnamed project") : QString::fromStdString(path.filename().string());
    const QString key = keyOf(path);
    if (cache.value(key + "/path").toString() == QString::fromStdString(path.string()) &&
        cache.value(key + "/head").toLongLong() == std::int64_t(s.head) &&
        cache.value(key + "/events").toULongLong() == s.events) {
      s.hexes = cache.value(key + "/hexes").toLongLong();
      s.thumbnail = QImage(cacheFolder() + "/" + key + ".png");
    }
    out.push_back(std::move(s));
  }
  return out;
}

void recordSessionSummary(const fs::path& path, const kernel::History& history, std::int64_t hexes,
                          const QImage& thumbnail) {
  if (!QDir().mkpath(cacheFolder())) return;
  const QString key = keyOf(path);
  QSettings cache(cacheFolder() + "/sessions.ini", QSettings::IniFormat);
  cache.setValue(key + "/path", QString::fromStdString(path.string()));
  cache.setValue(key + "/head", qlonglong(history.head()));
  cache.setValue(key + "/events", qulonglong(history.size()));
  cache.setValue(key + "/hexes", qlonglong(hexes));
  const QString png = cacheFolder() + "/" + key + ".png";
  if (thumbnail.isNull() || !scaledThumbnail(thumbnail).save(png, "PNG")) QFile::remove(png);
  // Summaries of projects that are gone (saved under a name, deleted) go too: the cache
  // stays the size of what can still be listed.
  for (const QString& group : cache.childGroups()) {
    std::error_code ec;
    if (fs::exists(cache.value(group + "/path").toString().toStdString(), ec) || ec) continue;
    cache.remove(group);
    QFile::remove(cacheFolder() + "/" + group + ".png");
  }
}

QImage renderThumbnail(Scene& scene, const RenderStyle& style) {
  // Twice the size, then scaled down: smooth edges without asking for multisampling.
  Camera camera;
  camera.setViewport(2 * kThumbnailWidth, 2 * kThumbnailHeight);
  camera.setStandardView("iso");
  Vec3 lo, hi;
  scene.bounds(lo, hi);
  camera.fit(lo, hi);
  return scaledThumbnail(renderScene(scene, camera, style));
}

bool completeFromFile(RecentSession& s, std::uintmax_t maxBytes) {
  if (bytesOf(s.path) > maxBytes) return false;
  try {
    const auto opened = storage::Project::openForReading(s.path);
    Scene scene(opened.document->mesh());
    const QImage image = renderThumbnail(scene, RenderStyle{});
    s.hexes = std::int64_t(opened.document->mesh().liveHexCount());
    s.thumbnail = image;
    // Recorded like a session the window left, so the next start needs no read.
    recordSessionSummary(s.path, opened.document->history(), *s.hexes, image);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace hexforge::gui
